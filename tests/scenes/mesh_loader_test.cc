#include "scenes/mesh_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A square pyramid (base 2 x 2 at z = 0, apex at z = 3) as OBJ text.
const char* kPyramidObj =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 3\n"
    "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";

std::string TetraStl() {
  // ASCII STL of a right tetrahedron, outward facets
  const char* facets[4][3] = {{"0 0 0", "0 1 0", "1 0 0"},
                              {"0 0 0", "1 0 0", "0 0 1"},
                              {"0 0 0", "0 0 1", "0 1 0"},
                              {"1 0 0", "0 1 0", "0 0 1"}};
  std::string s = "solid t\n";
  for (const auto& f : facets) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const char* v : f) s += std::string("   vertex ") + v + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid t\n";
}

// Each test gets a fresh temporary directory dir_.
class MeshLoaderTest : public ::testing::Test {
 protected:
  test_support::TempDir tmp_{"mesh"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(MeshLoaderTest, LoadsObjAndStlNormalised) {
  WriteFileAtomic(dir_ / "pyramid.obj", kPyramidObj);
  WriteFileAtomic(dir_ / "tetra.stl", TetraStl());
  WriteFileAtomic(dir_ / "notes.txt", "ignored");
  const auto meshes = LoadMeshDirectory(dir_);
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[0].name, "pyramid");
  EXPECT_EQ(meshes[1].name, "tetra");
  EXPECT_EQ(meshes[0].file_sha256.size(), 64u);
  const TriangleMesh& p = meshes[0].mesh;
  EXPECT_EQ(p.vertices.size(), 5u);
  EXPECT_EQ(p.triangles.size(), 6u);
  const MassProperties m = ComputeMassProperties(p);
  EXPECT_LT(m.centroid.norm(), 1e-9);
  // the pyramid's height (3) is its largest side: scaled by 1/3, volume (4 * 3 / 3) / 27
  EXPECT_NEAR(m.volume, 4.0 / 27.0, 1e-9);
  // the tetrahedron's STL triangles had separate vertices: joined into 4
  EXPECT_EQ(meshes[1].mesh.vertices.size(), 4u);
}

struct BadFile {
  const char* id;
  const char* name;
  std::string contents;
  const char* message;
};

class MeshLoaderBadFileTest : public MeshLoaderTest,
                              public ::testing::WithParamInterface<BadFile> {};

TEST_P(MeshLoaderBadFileTest, ClearErrorNamingTheFile) {
  const fs::path path = dir_ / GetParam().name;
  WriteFileAtomic(path, GetParam().contents);
  EXPECT_THAT(
      [&] { LoadMeshFile(path); },
      ThrowsMessage<InputError>(AllOf(HasSubstr(path.string()), HasSubstr(GetParam().message))));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MeshLoaderBadFileTest,
    ::testing::Values(
        BadFile{"empty_obj", "empty.obj", "", "cannot be read"},
        BadFile{"garbage_stl", "junk.stl", "this is not an stl file at all \x01\x02\x03",
                "cannot be read"},
        BadFile{"nan_vertex", "nan.obj",
                "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n", ""},
        BadFile{"open_surface", "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "not closed"},
        BadFile{
            "huge_ply_header", "huge.ply",
            "ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int "
            "vertex_indices\nend_header\n0 0 0\n",
            "declares 100000000 vertex elements"},
        BadFile{"zero_faces_obj", "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n", ""},
        BadFile{"zero_faces_ply", "points.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 0\nproperty list uchar int "
                "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
                ""},
        BadFile{"zero_faces_binary_stl", "empty.stl",
                std::string(80, 'x') + std::string("\x00\x00\x00\x00", 4), ""},
        BadFile{"huge_binary_stl_header", "huge.stl",
                std::string(80, 'x') + std::string("\x00\xe1\xf5\x05", 4) + std::string(50, '\0'),
                "declares 100000000 triangles, over the limit"},
        BadFile{"huge_ply_face_count", "faces.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 100000000\nproperty list uchar int "
                "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                "declares 100000000 face elements"},
        // a malformed PLY header assimp 5.2 never finishes reading (found by tests/fuzz/mesh)
        BadFile{"ply_header_assimp_hangs_on", "hang.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float\x80?"
                "\0\0header\n0 0 0\n1 0 0\n",
                "PLY header line 5: expected printable ASCII"},
        // a face list cut short: assimp 5.2's triangulation aborted the process on it (found by
        // tests/fuzz/mesh)
        BadFile{"ply_faces_cut_short", "cut_faces.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1indices\nend_hea2 3",
                "face 2 has no vertices"},
        BadFile{"ply_without_end_header", "open.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header"},
        BadFile{"truncated_binary_stl", "cut.stl",
                std::string(80, 'x') + std::string("\x10\x00\x00\x00", 4) + std::string(60, '\0'),
                "truncated file"}),
    [](const ::testing::TestParamInfo<BadFile>& info) { return std::string(info.param.id); });

TEST_F(MeshLoaderTest, MissingFileAndEmptyFolder) {
  EXPECT_THAT([&] { LoadMeshFile(dir_ / "nope.obj"); },
              ThrowsMessage<InputError>(HasSubstr("nope.obj': no such file")));
  EXPECT_THAT([&] { LoadMeshDirectory(dir_); },
              ThrowsMessage<InputError>(HasSubstr("holds no .obj")));
  EXPECT_THAT([&] { LoadMeshDirectory(dir_ / "missing"); },
              ThrowsMessage<InputError>(HasSubstr("is not a directory")));
}

}  // namespace
}  // namespace ft::scenes
