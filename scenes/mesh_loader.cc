#include "scenes/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <sstream>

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

bool IsPlyType(const std::string& t) {
  static const char* const kTypes[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                       "float", "double", "int8",    "uint8",  "int16", "uint16",
                                       "int32", "uint32", "float32", "float64"};
  return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes);
}

// Checks a PLY header line by line against the format (ply, format, comment or obj_info,
// element NAME COUNT, property TYPE NAME, property list TYPE TYPE NAME, end_header) and refuses
// absurd element counts, before assimp sees the file: assimp 5.2 loops without end on some
// malformed headers, and a 10^8-vertex header would take minutes and gigabytes.
void CheckPlyHeader(const std::string& bytes, const std::string& where) {
  std::istringstream lines(bytes.substr(0, 1 << 16));
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(where + ": PLY header line " + std::to_string(number) + ": " + what);
  };
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word, a, b, name;
    words >> word;
    const bool comment = word == "comment" || word == "obj_info";  // free text
    for (unsigned char c : line) {
      if (!comment && (c < 0x20 || c > 0x7e)) fail("expected printable ASCII");
    }
    if (number == 1) {
      if (word != "ply") fail("expected 'ply'");
    } else if (word == "end_header") {
      return;
    } else if (word == "format") {
      words >> a >> b;
      if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian") {
        fail("expected format ascii, binary_little_endian or binary_big_endian");
      }
    } else if (word == "element") {
      unsigned long long count = 0;
      if (!(words >> name >> count)) fail("expected 'element NAME COUNT'");
      const std::size_t limit = name == "face" ? kMaxMeshTriangles : kMaxMeshVertices;
      if (count > limit) {
        throw InputError(where + ": its header declares " + std::to_string(count) + " " + name +
                         " elements, over the limit of " + std::to_string(limit));
      }
    } else if (word == "property") {
      words >> a;
      const bool ok = a == "list" ? (words >> a >> b >> name) && IsPlyType(a) && IsPlyType(b)
                                  : IsPlyType(a) && (words >> name);
      if (!ok) fail("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
    } else if (!comment) {
      fail("unexpected '" + word + "'");
    }
  }
  fail("no end_header in the first 64 KiB");
}

// Refuses, before assimp allocates for them, absurd element counts a PLY header or binary STL
// declares, and malformed PLY headers (CheckPlyHeader).
void CheckDeclaredSize(const fs::path& file, const std::string& where) {
  const std::string ext = LowerExtension(file);
  if (ext == ".ply") {
    CheckPlyHeader(ReadFile(file), where);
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

// Faces assimp's post-processing would abort the process on (its checks are assertions): a face
// without indices, or a mesh declaring polygons that has none (its PLY reader makes such meshes
// from a face list cut short).
void CheckFaces(const aiScene& scene, const std::string& where) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    bool polygons = false;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      if (mesh.mFaces[f].mNumIndices == 0 || mesh.mFaces[f].mIndices == nullptr) {
        throw InputError(where + ": face " + std::to_string(f) + " has no vertices");
      }
      polygons = polygons || mesh.mFaces[f].mNumIndices > 3;
    }
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_POLYGON) != 0 && !polygons) {
      throw InputError(where +
                       ": malformed faces (the file declares polygons its faces do "
                       "not have; a face list cut short?)");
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
  // read and validated first, post-processed after CheckFaces()
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(where + ": cannot be read (" + importer.GetErrorString() + ")");
  }
  CheckFaces(*scene, where);
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType);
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
