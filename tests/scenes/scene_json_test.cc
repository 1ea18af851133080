#include "scenes/scene_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scenes/scene_sampler.h"
#include "tests/support/temp_tree.h"

namespace ft::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(SceneJsonTest, RoundTripIsExact) {
  const SceneSpec a = SampleScene(PresetByName("movi-a"), 1234);
  const test_support::TempDir tmp("scene_json");
  const fs::path path = tmp.path() / "scene.json";
  WriteSceneJson(path, a);
  const SceneSpec b = ReadSceneJson(path);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.camera.position, a.camera.position);
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(b.objects[i].shape, a.objects[i].shape);
    EXPECT_EQ(b.objects[i].position, a.objects[i].position);  // bit-exact doubles
    EXPECT_EQ(b.objects[i].rotation.coeffs(), a.objects[i].rotation.coeffs());
    EXPECT_EQ(b.objects[i].mass, a.objects[i].mass);
    EXPECT_EQ(b.objects[i].material.friction, a.objects[i].material.friction);
  }
  // and writing it again gives the same bytes
  const fs::path again = tmp.path() / "scene2.json";
  WriteSceneJson(again, b);
  EXPECT_EQ(ReadFile(path), ReadFile(again));
}

TEST(SceneJsonTest, CameraRecordsKubricIntrinsics) {
  const OrderedJson j = ToJson(CameraSpec{});
  EXPECT_EQ(j["K"][0][0].get<double>(), 280.0);
  EXPECT_EQ(j["K"][1][1].get<double>(), 280.0);
  EXPECT_EQ(j["K"][0][2].get<double>(), 128.0);
  EXPECT_EQ(j["K"][1][2].get<double>(), 128.0);
}

TEST(SceneJsonTest, BadFieldsNameTheFileAndField) {
  const test_support::TempDir tmp("scene_bad");
  const fs::path path = tmp.path() / "scene.json";
  OrderedJson j = ToJson(SampleScene(PresetByName("movi-a"), 1));
  j["objects"][0]["colour"] = "red";
  WriteFileAtomic(path, j.dump());
  EXPECT_THAT([&] { ReadSceneJson(path); },
              ThrowsMessage<InputError>(HasSubstr("objects[0].colour: unknown key")));
  j = ToJson(SampleScene(PresetByName("movi-a"), 1));
  j["objects"][1]["rotation_wxyz"] = {1, 1, 0, 0};
  WriteFileAtomic(path, j.dump());
  EXPECT_THAT(
      [&] { ReadSceneJson(path); },
      ThrowsMessage<InputError>(HasSubstr("objects[1].rotation_wxyz: expected a unit quaternion")));
}

// Values a scene.json from outside may hold that no engine can simulate: refused, naming the
// file and the field.
TEST(SceneJsonTest, ValuesOutOfRangeForTheEnginesAreRefused) {
  const test_support::TempDir tmp("scene_range");
  const fs::path path = tmp.path() / "scene.json";
  const OrderedJson good = ToJson(SampleScene(PresetByName("movi-a"), 1));
  auto expect_refused = [&](const std::function<void(OrderedJson*)>& edit, const char* message) {
    OrderedJson j = good;
    edit(&j);
    WriteFileAtomic(path, j.dump());
    EXPECT_THAT([&] { ReadSceneJson(path); },
                ThrowsMessage<InputError>(AllOf(HasSubstr(path.string()), HasSubstr(message))));
  };
  expect_refused([](OrderedJson* j) { (*j)["objects"][0]["scale"] = -1.0; },
                 "objects[0]: expected 0 < scale <= 1000");
  expect_refused([](OrderedJson* j) { (*j)["objects"][1]["mass"] = 1e300; },
                 "objects[1]: expected 0 < scale <= 1000 and 0 < mass <= 1000000 kg");
  expect_refused(
      [](OrderedJson* j) {
        (*j)["objects"][0]["position"] = {0.0, 1e300, 0.0};
      },
      "objects[0].position: expected each component within +-10000 m");
  expect_refused(
      [](OrderedJson* j) {
        (*j)["velocity"]["max"] = {1e9, 0.0, 0.0};
      },
      "velocity.max: expected each component within +-1000 m/s, got [1e+09, 0, 0]");
  expect_refused(
      [](OrderedJson* j) {
        (*j)["velocity"]["min"] = {-1e9, 0.0, 0.0};
      },
      "velocity.min: expected each component within +-1000 m/s");
  expect_refused(
      [](OrderedJson* j) {
        (*j)["gravity"] = {0.0, 0.0, -1e9};
      },
      "gravity: expected each component within +-1000 m/s^2");
  expect_refused(
      [](OrderedJson* j) {
        (*j)["camera"]["position"] = {1e12, 0.0, 0.0};
      },
      "camera.position: expected each component within +-10000 m");
  expect_refused([](OrderedJson* j) { (*j)["camera"]["width"] = -64; },
                 "resolution must be within 1..2048 px, got -64x");
  // NaN and infinite poses cannot be written in JSON; the literals and overflowing numbers
  // are refused by the parser, naming the file
  std::string text = good.dump();
  const std::string key = "\"position\":[";
  const std::size_t at = text.find(key) + key.size();
  for (const char* bad : {"NaN", "Infinity", "1e400"}) {
    std::string t = text;  // the first object's position becomes [bad, 0, 0]
    t.replace(at, t.find(']', at) - at, std::string(bad) + ",0,0");
    WriteFileAtomic(path, t);
    EXPECT_THAT(
        [&] { ReadSceneJson(path); },
        ThrowsMessage<InputError>(AllOf(HasSubstr(path.string()), HasSubstr("is not valid JSON"))))
        << bad;
  }
}

}  // namespace
}  // namespace ft::scenes
