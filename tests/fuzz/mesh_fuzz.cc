// The mesh loader (scenes/mesh_loader.h): OBJ, STL, PLY, glTF and GLB bytes through assimp and
// the loader's own checks. The first byte picks the file's extension, the rest are its bytes.
#include "scenes/mesh_loader.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(mesh) {
  if (size < 1) return;
  const auto& extensions = ft::scenes::MeshFileExtensions();
  const std::string& ext = extensions[data[0] % extensions.size()];
  const auto path = ft::fuzz::WriteScratchFile("mesh" + ext, ft::fuzz::AsText(data + 1, size - 1));
  ft::fuzz::ExpectRefusal([&] { ft::scenes::LoadMeshFile(path); });
}
