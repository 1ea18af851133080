// The scene.json reader (scenes/scene_json.h), as the benchmark reads a dataset's scenes.
#include "scenes/scene_json.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(scene_json) {
  const auto path = ft::fuzz::WriteScratchFile("scene.json", ft::fuzz::AsText(data, size));
  ft::fuzz::ExpectRefusal([&] {
    const ft::scenes::SceneSpec scene = ft::scenes::ReadSceneJson(path);
    ft::scenes::ToJson(scene).dump();
  });
}
