#include "scenes/scene_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scenes/scene_sampler.h"

namespace ft::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(SceneJsonTest, RoundTripIsExact) {
  const SceneSpec a = SampleScene(PresetByName("movi-a"), 1234);
  const fs::path path = fs::temp_directory_path() / "ft_scene_json_test.json";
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
  const fs::path again = fs::temp_directory_path() / "ft_scene_json_test2.json";
  WriteSceneJson(again, b);
  EXPECT_EQ(ReadFile(path), ReadFile(again));
  fs::remove(path);
  fs::remove(again);
}

TEST(SceneJsonTest, CameraRecordsKubricIntrinsics) {
  const OrderedJson j = ToJson(CameraSpec{});
  EXPECT_EQ(j["K"][0][0].get<double>(), 280.0);
  EXPECT_EQ(j["K"][1][1].get<double>(), 280.0);
  EXPECT_EQ(j["K"][0][2].get<double>(), 128.0);
  EXPECT_EQ(j["K"][1][2].get<double>(), 128.0);
}

TEST(SceneJsonTest, BadFieldsNameTheFileAndField) {
  const fs::path path = fs::temp_directory_path() / "ft_scene_bad.json";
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
  fs::remove(path);
}

}  // namespace
}  // namespace ft::scenes
