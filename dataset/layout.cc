#include "dataset/layout.h"

#include <cstdio>

namespace ft::dataset {
namespace fs = std::filesystem;

namespace {

std::string Format(const char* pattern, int value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, pattern, value);
  return buf;
}

}  // namespace

std::string SceneId(int index) { return Format("%05d", index); }
std::string FutureName(int future) { return Format("f%03d", future); }

fs::path ManifestPath(const fs::path& root) { return root / kManifestJson; }

fs::path ShardManifestPath(const fs::path& root, int shard_index, int shard_count) {
  return root / ("dataset.shard-" + std::to_string(shard_index) + "-of-" +
                 std::to_string(shard_count) + ".json");
}

bool IsShardManifestName(const std::string& name) {
  const std::string prefix = "dataset.shard-", suffix = ".json";
  return name.size() > prefix.size() + suffix.size() && name.rfind(prefix, 0) == 0 &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

fs::path SplitDir(const fs::path& root, const std::string& split) { return root / split; }

fs::path SceneDir(const fs::path& root, const std::string& split, const std::string& scene_id) {
  return SplitDir(root, split) / scene_id;
}

fs::path SceneStagingDir(const fs::path& root, const std::string& split,
                         const std::string& scene_id) {
  return SplitDir(root, split) / ("." + scene_id + ".staging");
}

fs::path SceneRecordPath(const fs::path& root, const std::string& split,
                         const std::string& scene_id) {
  return SplitDir(root, split) / ("." + scene_id + ".record.json");
}

fs::path DefaultViewerDir(const fs::path& root, const std::string& split) {
  return root / (split + ".view");
}

fs::path FutureFramesDir(int future) { return fs::path("frames") / FutureName(future); }

fs::path FrameRgbPath(int future, int frame) {
  return FutureFramesDir(future) / Format("rgb_%05d.png", frame);
}

fs::path FrameMaskPath(int future, int frame) {
  return FutureFramesDir(future) / Format("mask_%05d.png", frame);
}

fs::path FutureDepthPath(int future) { return FutureFramesDir(future) / "depth.npy"; }

fs::path FutureForwardFlowPath(int future) { return FutureFramesDir(future) / "forward_flow.npy"; }

fs::path FutureBackwardFlowPath(int future) {
  return FutureFramesDir(future) / "backward_flow.npy";
}

fs::path FutureEventsPath(int future) { return FutureFramesDir(future) / "events.json"; }

}  // namespace ft::dataset
