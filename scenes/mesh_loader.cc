#include "scenes/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdio>
#include <cstring>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"

namespace ft::scenes {
namespace fs = std::filesystem;

namespace {

std::string LowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Appends one aiMesh's triangles (world transform `xf` applied) to `out`.
void AppendMesh(const aiMesh& m, const aiMatrix4x4& xf, TriangleMesh* out,
                const std::string& where) {
  if (out->vertices.size() + m.mNumVertices > kMaxMeshVertices) {
    throw InputError(where + ": more than " + std::to_string(kMaxMeshVertices) + " vertices");
  }
  const int base = static_cast<int>(out->vertices.size());
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const aiVector3D v = xf * m.mVertices[i];
    out->vertices.emplace_back(v.x, v.y, v.z);
  }
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
    out->triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2]));
  }
}

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh* out, const std::string& where) {
  const aiMatrix4x4 xf = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k)
    AppendMesh(*scene.mMeshes[node.mMeshes[k]], xf, out, where);
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    AppendNode(scene, *node.mChildren[c], xf, out, where);
}

// Reads the element counts a PLY header or binary STL declares and refuses absurd ones
// before assimp allocates for them (a 10^8-vertex header would take minutes and gigabytes).
void CheckDeclaredSize(const fs::path& file, const std::string& where) {
  const std::string ext = LowerExtension(file);
  if (ext == ".ply") {
    const std::string head = ReadFile(file).substr(0, 1 << 16);
    const std::size_t end = head.find("end_header");
    std::size_t pos = 0;
    while ((pos = head.find("element ", pos)) != std::string::npos && pos < end) {
      char kind[32] = {0};
      unsigned long long count = 0;
      if (std::sscanf(head.c_str() + pos, "element %31s %llu", kind, &count) == 2) {
        const std::size_t limit =
            std::string(kind) == "face" ? kMaxMeshTriangles : kMaxMeshVertices;
        if (count > limit) {
          throw InputError(where + ": its header declares " + std::to_string(count) + " " + kind +
                           " elements, over the limit of " + std::to_string(limit));
        }
      }
      pos += 8;
    }
  } else if (ext == ".stl") {
    const std::string bytes = ReadFile(file);
    if (bytes.size() >= 84 && bytes.compare(0, 5, "solid") != 0) {
      std::uint32_t triangles = 0;
      std::memcpy(&triangles, bytes.data() + 80, 4);
      if (triangles > kMaxMeshTriangles) {
        throw InputError(where + ": its header declares " + std::to_string(triangles) +
                         " triangles, over the limit of " + std::to_string(kMaxMeshTriangles));
      }
      if (bytes.size() != 84 + 50ull * triangles) {
        throw InputError(where + ": binary STL of " + std::to_string(bytes.size()) +
                         " bytes, expected " + std::to_string(84 + 50ull * triangles) + " for " +
                         std::to_string(triangles) + " triangles (truncated file?)");
      }
    }
  }
}

}  // namespace

const std::vector<std::string>& MeshFileExtensions() {
  static const std::vector<std::string> kExt = {".obj", ".stl", ".ply", ".gltf", ".glb"};
  return kExt;
}

LoadedMesh LoadMeshFile(const fs::path& file) {
  const std::string where = "mesh '" + file.string() + "'";
  if (!fs::is_regular_file(file)) throw InputError(where + ": no such file");
  LoadedMesh out;
  out.name = file.stem().string();
  out.file = file;
  out.file_sha256 = Sha256File(file);

  CheckDeclaredSize(file, where);
  Assimp::Importer importer;
  // refuse absurd inputs before assimp allocates for them
  importer.SetPropertyInteger(AI_CONFIG_PP_SLM_VERTEX_LIMIT, static_cast<int>(kMaxMeshVertices));
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(where + ": cannot be read (" + importer.GetErrorString() + ")");
  }
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), &out.mesh, where);
  out.mesh = NormalizeMesh(out.mesh, where);
  return out;
}

std::vector<LoadedMesh> LoadMeshDirectory(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError("--mesh-dir: '" + dir.string() + "' is not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto& exts = MeshFileExtensions();
    if (e.is_regular_file() &&
        std::find(exts.begin(), exts.end(), LowerExtension(e.path())) != exts.end()) {
      files.push_back(e.path());
    }
  }
  if (files.empty()) {
    throw InputError("--mesh-dir: '" + dir.string() +
                     "' holds no .obj, .stl, .ply, .gltf or .glb file");
  }
  std::sort(files.begin(), files.end());
  std::vector<LoadedMesh> meshes;
  for (const auto& f : files) {
    meshes.push_back(LoadMeshFile(f));
    for (std::size_t k = 0; k + 1 < meshes.size(); ++k) {
      if (meshes[k].name == meshes.back().name) {
        throw InputError("--mesh-dir: '" + meshes[k].file.string() + "' and '" + f.string() +
                         "' have the same name '" + meshes.back().name + "'");
      }
    }
  }
  return meshes;
}

}  // namespace ft::scenes
