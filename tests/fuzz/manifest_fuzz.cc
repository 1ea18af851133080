// The dataset.json reader (dataset/manifest.h) and the scene list built from it
// (dataset/scene_files.h).
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(manifest) {
  const auto path =
      ft::fuzz::WriteScratchFile("dataset/dataset.json", ft::fuzz::AsText(data, size));
  ft::fuzz::ExpectRefusal([&] {
    const ft::dataset::Manifest manifest = ft::dataset::Manifest::Read(path.parent_path());
    for (const std::string& name : manifest.SplitNames()) {
      for (const ft::dataset::SceneFiles& scene : ft::dataset::SplitScenes(manifest, name)) {
        scene.entry().Sha256("tracks.npy");
        scene.CheckArray("tracks.npy", "float32", {1, 2, 4, 4, 2});
      }
    }
  });
}
