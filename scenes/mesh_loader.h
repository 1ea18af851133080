#pragma once
// User meshes: OBJ, STL, PLY and glTF files read through assimp and normalised like every
// mesh shape (scenes/triangle_mesh.h).
#include <filesystem>
#include <string>
#include <vector>

#include "scenes/triangle_mesh.h"

namespace ft::scenes {

// A mesh file loaded as a shape.
struct LoadedMesh {
  std::string name;  // file stem, e.g. "teapot" for teapot.obj
  std::filesystem::path file;
  std::string file_sha256;  // of the file's bytes
  TriangleMesh mesh;        // normalised
};

// Extensions read (lower case, with the dot): .obj .stl .ply .gltf .glb
const std::vector<std::string>& MeshFileExtensions();

// Loads one file: all its meshes are merged, triangulated, identical vertices joined.
// Throws ft::InputError naming the file for a missing or unreadable file, a format assimp
// rejects, an empty or degenerate mesh, NaN coordinates or more than kMaxMeshVertices.
LoadedMesh LoadMeshFile(const std::filesystem::path& file);

// Loads every mesh file of `dir` (sorted by file name; other files are ignored). Throws
// ft::InputError if the folder does not exist, holds no mesh file, or two files share a stem.
std::vector<LoadedMesh> LoadMeshDirectory(const std::filesystem::path& dir);

}  // namespace ft::scenes
