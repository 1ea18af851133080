#include "scenes/preset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft::scenes {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(PresetTest, MoviADefaultsMatchTheSpec) {
  const PresetConfig c = PresetByName("movi-a");
  EXPECT_EQ(c.min_objects, 3);
  EXPECT_EQ(c.max_objects, 10);
  EXPECT_EQ(c.colors.size(), 8u);
  EXPECT_EQ(c.colors[0].name, "blue");
  EXPECT_EQ(c.colors[0].rgb255, Eigen::Vector3d(42, 75, 215));
  EXPECT_EQ(c.floor.friction, 0.3);
  EXPECT_EQ(c.floor.restitution, 0.5);
  EXPECT_EQ(c.gravity, Eigen::Vector3d(0, 0, -10));
  EXPECT_EQ(c.timing.frames, 24);
  EXPECT_DOUBLE_EQ(c.timing.StepSeconds(), 1.0 / 240);
  EXPECT_EQ(c.camera.Intrinsics()(0, 0), 280.0);
}

TEST(PresetTest, OverridesApplyAndUnknownKeysAreErrors) {
  PresetConfig c = PresetByName("movi-a");
  ApplyOverrides(Json::parse(R"({"max_objects": 4, "timing": {"frames": 30},
                                 "camera": {"focal_length_mm": 50}})"),
                 "cfg.json", &c);
  EXPECT_EQ(c.max_objects, 4);
  EXPECT_EQ(c.timing.frames, 30);
  EXPECT_EQ(c.timing.fps, 12.0);  // untouched fields keep their defaults
  EXPECT_EQ(c.camera.focal_length_mm, 50.0);
  EXPECT_THAT([&] { ApplyOverrides(Json::parse(R"({"max_object": 4})"), "cfg.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("cfg.json: max_object: unknown key")));
  EXPECT_THAT([&] { ApplyOverrides(Json::parse(R"({"timing": {"frames": 1}})"), "cfg.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("frames must be >= 2")));
  EXPECT_THAT([&] { ApplyOverrides(Json::parse(R"({"min_objects": -1})"), "cfg.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("min_objects must be >= 1")));
  EXPECT_THAT(
      [&] { ApplyOverrides(Json::parse(R"({"shapes": ["cube", "blob"]})"), "cfg.json", &c); },
      ThrowsMessage<InputError>(HasSubstr("unknown shape 'blob'")));
  EXPECT_THAT([&] { ApplyOverrides(Json::parse(R"([1, 2])"), "cfg.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("expected a JSON object")));
}

TEST(PresetTest, UnknownPresetListsValidOnes) {
  EXPECT_THAT([] { PresetByName("movi-z"); },
              ThrowsMessage<InputError>(HasSubstr("unknown preset 'movi-z' (valid: movi-a")));
}

}  // namespace
}  // namespace ft::scenes
