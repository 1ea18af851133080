// User meshes end to end: an OBJ and an STL written here are loaded through --mesh-dir,
// scenes are generated with them, and the track/mask consistency of tests/render holds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "generator/generator.h"
#include "scenes/scene_json.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

namespace fs = std::filesystem;

// A square pyramid (base 2 x 2, height 3).
const char* kPyramidObj =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 3\n"
    "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";

// A 1 x 2 x 0.5 box as ASCII STL, outward facets.
std::string BoxStl() {
  const double a = 1, b = 2, c = 0.5;
  auto v = [&](int k) {
    return std::to_string(k & 1 ? a : 0) + " " + std::to_string(k & 2 ? b : 0) + " " +
           std::to_string(k & 4 ? c : 0);
  };
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  std::string s = "solid box\n";
  for (const auto& t : f) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int k : t) s += "vertex " + v(k) + "\n";
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid box\n";
}

TEST(MeshDirTest, UserMeshesRenderWithConsistentTracksAndMasks) {
  test_support::TempDir dir("mesh_dir");
  const fs::path meshes = dir.path() / "meshes";
  fs::create_directories(meshes);
  WriteFileAtomic(meshes / "pyramid.obj", kPyramidObj);
  WriteFileAtomic(meshes / "slab.stl", BoxStl());
  WriteFileAtomic(dir.path() / "only_meshes.json", "{\"shapes\": []}");

  GenerateConfig c;
  c.out = dir.path() / "data";
  c.split = "mine";
  c.scenes = 2;
  c.futures = 3;
  c.frames = dataset::FramesKept::kNone;
  c.config_file = dir.path() / "only_meshes.json";
  c.mesh_dir = meshes;
  GenerateDataset(c);

  long visible = 0, agree = 0, mesh_objects = 0;
  for (const char* id : {"00000", "00001"}) {
    const fs::path scene_dir = c.out / "mine" / id;
    // scene.json records each mesh's file and content hash, and reads back
    const Json scene = ReadJsonFile(scene_dir / "scene.json");
    for (const auto& o : scene["objects"]) {
      ASSERT_EQ(o["shape"], "mesh");
      const std::string name = o["mesh"]["name"];
      EXPECT_TRUE(name == "pyramid" || name == "slab");
      EXPECT_EQ(o["mesh"]["sha256"].get<std::string>().size(), 64u);
      EXPECT_THAT(o["mesh"]["source"].get<std::string>(),
                  ::testing::EndsWith(name == "pyramid" ? ".obj" : ".stl"));
      ++mesh_objects;
    }
    EXPECT_NO_THROW(scenes::ReadSceneJson(scene_dir / "scene.json"));

    // frame 0: every visible query point lies on the object the mask shows at its pixel
    const Image8 mask = ReadPng(scene_dir / "mask.png");
    const NpyArray tracks = ReadNpy(scene_dir / "tracks.npy");
    const NpyArray vis = ReadNpy(scene_dir / "visible.npy");
    const NpyArray objects = ReadNpy(scene_dir / "query_objects.npy");
    const int g = static_cast<int>(objects.shape[0]);
    for (int q = 0; q < g * g; ++q) {
      if (!vis.Data<std::uint8_t>()[q]) continue;
      const float* xy = tracks.Data<float>() + 2 * q;
      const int px = static_cast<int>(xy[0]), py = static_cast<int>(xy[1]);
      ++visible;
      agree += mask.pixels[static_cast<std::size_t>(py) * mask.width + px] ==
               objects.Data<std::uint8_t>()[q];
    }
    // some queries hit the meshes
    int on_objects = 0;
    for (int q = 0; q < g * g; ++q) on_objects += objects.Data<std::uint8_t>()[q] > 0;
    EXPECT_GT(on_objects, 0);
  }
  EXPECT_GT(mesh_objects, 5);
  EXPECT_GT(visible, 1000);
  EXPECT_GE(static_cast<double>(agree), 0.995 * visible);
}

TEST(MeshDirTest, BadMeshFileFailsBeforeAnythingIsWritten) {
  test_support::TempDir dir("mesh_dir_bad");
  const fs::path meshes = dir.path() / "meshes";
  fs::create_directories(meshes);
  WriteFileAtomic(meshes / "broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  GenerateConfig c;
  c.out = dir.path() / "data";
  c.mesh_dir = meshes;
  EXPECT_THAT([&] { GenerateDataset(c); },
              ::testing::ThrowsMessage<ft::InputError>(::testing::HasSubstr("broken.obj")));
  EXPECT_FALSE(fs::exists(c.out / "train" / "00000"));
}

}  // namespace
}  // namespace ft::generator
