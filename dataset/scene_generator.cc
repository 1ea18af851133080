#include "dataset/scene_generator.h"

#include <cstdio>
#include <vector>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/rng.h"
#include "scenes/scene_json.h"
#include "scenes/scene_sampler.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::dataset {
namespace fs = std::filesystem;

std::string SceneId(int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%05d", index);
  return buf;
}

SceneWorker::SceneWorker(const GenerateConfig& config, const scenes::PresetConfig& preset)
    : config_(config), preset_(preset), engine_(sim::MakeEngine(config.engine)) {}

namespace {

// Removes a staging directory unless it was committed.
class StagingDir {
 public:
  explicit StagingDir(fs::path path) : path_(std::move(path)) {
    std::error_code ec;
    fs::remove_all(path_, ec);
    fs::create_directories(path_, ec);
    if (ec) {
      throw IoError("dataset::SceneWorker: cannot create '" + path_.string() + "': " + ec.message());
    }
  }
  ~StagingDir() {
    if (!committed_) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  void CommitTo(const fs::path& final_path) {
    CommitDirectory(path_, final_path);
    committed_ = true;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool committed_ = false;
};

OrderedJson FutureJson(int f, const sim::FutureRollout& r) {
  OrderedJson velocities = OrderedJson::array();
  for (const auto& v : r.velocities) velocities.push_back({v.x(), v.y(), v.z()});
  return {{"index", f}, {"seed", r.seed}, {"attempt", r.attempt},
          {"initial_velocities", velocities}};
}

}  // namespace

SceneRecord SceneWorker::Generate(int index) {
  SceneRecord record;
  record.index = index;
  record.id = SceneId(index);
  record.seed = SceneSeed(config_.seed, config_.split, static_cast<std::uint64_t>(index));

  // sample the initial state shared by every future
  const scenes::SceneSpec scene = scenes::SampleScene(preset_, record.seed);
  record.objects = static_cast<int>(scene.objects.size());
  record.placement_attempt = scene.placement_attempt;

  // roll out the futures; poses.npy is float32 [F, T, N, 7]
  const int frames = scene.timing.frames, n = record.objects;
  std::vector<float> poses;
  poses.reserve(static_cast<std::size_t>(config_.futures) * frames * n * 7);
  OrderedJson futures = OrderedJson::array();
  for (int f = 0; f < config_.futures; ++f) {
    const sim::FutureRollout r =
        sim::RollOutFuture(*engine_, scene, f, sim::RolloutLimits{}, config_.max_future_attempts);
    for (int k = 0; k < sim::kRolloutFaultCount; ++k) record.rejections[k] += r.rejections[k];
    for (double v : r.trajectory.data()) poses.push_back(static_cast<float>(v));
    futures.push_back(FutureJson(f, r));
  }

  // write everything under a staging name, then rename the directory into place
  const fs::path split_dir = config_.out / config_.split;
  StagingDir staging(split_dir / ("." + record.id + ".staging"));
  OrderedJson scene_json = scenes::ToJson(scene);
  scene_json["futures"] = futures;
  WriteJsonFile(staging.path() / "scene.json", scene_json);
  WriteNpy(staging.path() / "poses.npy",
           {config_.futures, frames, n, static_cast<std::int64_t>(sim::Trajectory::kPoseSize)},
           poses);
  for (const auto& entry : fs::recursive_directory_iterator(staging.path())) {
    if (!entry.is_regular_file()) continue;
    record.files[fs::relative(entry.path(), staging.path()).generic_string()] =
        Sha256File(entry.path());
  }
  staging.CommitTo(split_dir / record.id);
  return record;
}

}  // namespace ft::dataset
