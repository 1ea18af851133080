#include "generator/scene_generator.h"

#include <cstdio>
#include <vector>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "core/rng.h"
#include "dataset/layout.h"
#include "generator/future_outputs.h"
#include "render/depth_flow.h"
#include "render/rollout_renderer.h"
#include "scenes/scene_json.h"
#include "scenes/scene_sampler.h"
#include "scenes/trajectory.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::generator {
namespace fs = std::filesystem;

OrderedJson SceneEntry(const SceneRecord& r) {
  OrderedJson rejections = OrderedJson::object();
  for (int k = 1; k < sim::kRolloutFaultCount; ++k) {
    rejections[sim::RolloutFaultName(static_cast<sim::RolloutFault>(k))] = r.rejections[k];
  }
  OrderedJson files = OrderedJson::object();
  for (const auto& [name, sha] : r.files) files[name] = {{"sha256", sha}};
  return {{"index", r.index},
          {"id", r.id},
          {"seed", r.seed},
          {"objects", r.objects},
          {"placement_attempt", r.placement_attempt},
          {"rejected_futures", rejections},
          {"files", files}};
}

SceneWorker::SceneWorker(const GenerateConfig& config, const scenes::PresetConfig& preset,
                         const std::vector<scenes::ShapeOption>& pool)
    : config_(config), preset_(preset), pool_(pool), engine_(sim::MakeEngine(config.engine)) {
  render::RolloutRendererOptions options;
  options.tracks.grid_x = options.tracks.grid_y = config.grid;
  renderer_ = std::make_unique<render::RolloutRenderer>(options);
  depth_flow_ = std::make_unique<render::DepthFlow>();
  rendered_ = std::make_unique<render::RenderedRollout>();
}

SceneWorker::~SceneWorker() = default;

std::string SceneWorker::renderer_info() const { return renderer_->renderer_info(); }

namespace {

// Removes a staging directory unless it was committed.
class StagingDir {
 public:
  explicit StagingDir(fs::path path) : path_(std::move(path)) {
    std::error_code ec;
    fs::remove_all(path_, ec);
    fs::create_directories(path_, ec);
    if (ec) {
      throw IoError("generator::SceneWorker: cannot create '" + path_.string() +
                    "': " + ec.message());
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
  return {
      {"index", f}, {"seed", r.seed}, {"attempt", r.attempt}, {"initial_velocities", velocities}};
}

}  // namespace

SceneArrays SceneWorker::Compute(int index, const FutureFramesSink& sink) {
  SceneArrays out;
  SceneRecord& record = out.record;
  record.index = index;
  record.id = dataset::SceneId(index);
  record.seed = SceneSeed(config_.seed, config_.split, static_cast<std::uint64_t>(index));

  // sample the initial state shared by every future
  const scenes::SceneSpec scene = scenes::SampleScene(preset_, pool_, record.seed);
  record.objects = static_cast<int>(scene.objects.size());
  record.placement_attempt = scene.placement_attempt;
  renderer_->BeginScene(scene);

  const int frames = scene.timing.frames, n = record.objects, futures = config_.futures;
  const int g = config_.grid;
  out.futures = futures;
  out.frames = frames;
  out.objects = n;
  out.grid = g;
  out.width = scene.camera.width;
  out.height = scene.camera.height;

  // per future: roll out, render, keep tracks; frames go to the sink as they are made
  out.poses.reserve(static_cast<std::size_t>(futures) * frames * n * 7);
  out.tracks.reserve(static_cast<std::size_t>(futures) * frames * g * g * 2);
  out.visible.reserve(static_cast<std::size_t>(futures) * frames * g * g);
  OrderedJson future_records = OrderedJson::array();
  render::RenderedRollout& rendered = *rendered_;
  const Outputs& outputs = config_.outputs;
  for (int f = 0; f < futures; ++f) {
    const sim::FutureRollout r = sim::RollOutFuture(*engine_, scene, f, sim::RolloutLimits{},
                                                    config_.max_future_attempts, 0, outputs.events);
    for (int k = 0; k < sim::kRolloutFaultCount; ++k) record.rejections[k] += r.rejections[k];
    for (double v : r.trajectory.data()) out.poses.push_back(static_cast<float>(v));
    future_records.push_back(FutureJson(f, r));

    // the frame-0 picture and mask once per scene; every frame's where frames "all" keeps
    // them or the depth and flow (made from the label buffers, camera z included) are asked for
    const bool all_frames = config_.frames == FramesKept::kAll;
    const bool depth_flow = outputs.depth || outputs.flow;
    const render::FrameSet first = f == 0 ? render::FrameSet::kFirst : render::FrameSet::kNone;
    render::RolloutPasses passes;
    passes.rgb = all_frames && outputs.rgb ? render::FrameSet::kAll : first;
    passes.labels = (all_frames && outputs.mask) || depth_flow ? render::FrameSet::kAll : first;
    passes.label_depth = depth_flow;
    renderer_->RenderRollout(r.trajectory, passes, &rendered);
    out.tracks.insert(out.tracks.end(), rendered.tracks.xy.begin(), rendered.tracks.xy.end());
    out.visible.insert(out.visible.end(), rendered.tracks.visible.begin(),
                       rendered.tracks.visible.end());
    if (f == 0) {
      // frame 0 is shared by every future: the conditioning image and its mask
      out.image = rendered.frames[0].rgb;
      out.mask = rendered.frames[0].ids;
      out.query_objects = rendered.tracks.query_objects;
    }
    if (sink) sink(f, r, rendered);
  }
  out.scene_json = scenes::ToJson(scene);
  out.scene_json["futures"] = future_records;
  return out;
}

SceneRecord SceneWorker::Generate(int index) {
  StagingDir staging(dataset::SceneStagingDir(config_.out, config_.split, dataset::SceneId(index)));
  const fs::path& dir = staging.path();
  PngWriteOptions png;
  png.compression_level = 1;

  // every frame's PNGs (frames "all") and the optional outputs go to disk as they are made
  const bool all_frames = config_.frames == FramesKept::kAll;
  const Outputs& outputs = config_.outputs;
  SceneArrays s = Compute(
      index, [&](int f, const sim::FutureRollout& r, const render::RenderedRollout& rendered) {
        if (all_frames && (outputs.rgb || outputs.mask)) {
          fs::create_directories(dir / dataset::FutureFramesDir(f));
          for (int t = 0; t < static_cast<int>(rendered.frames.size()); ++t) {
            const render::Frame& frame = rendered.frames[t];
            if (outputs.rgb) {
              WritePng(dir / dataset::FrameRgbPath(f, t), frame.rgb.data(), rendered.width,
                       rendered.height, 3, png);
            }
            if (outputs.mask) {
              WritePng(dir / dataset::FrameMaskPath(f, t), frame.ids.data(), rendered.width,
                       rendered.height, 1, png);
            }
          }
        }
        WriteFutureOutputs(dir, f, outputs, *renderer_, r.trajectory, rendered, r.events,
                           depth_flow_.get());
      });

  // frame 0, the arrays and the scene description, then the directory is renamed into place
  const int w = s.width, h = s.height, g = s.grid;
  WritePng(dir / dataset::kImagePng, s.image.data(), w, h, 3, png);
  WritePng(dir / dataset::kMaskPng, s.mask.data(), w, h, 1, png);
  WriteNpy(dir / dataset::kQueryObjectsNpy, {g, g}, s.query_objects);
  WriteJsonFile(dir / dataset::kSceneJson, s.scene_json);
  WriteNpy(dir / dataset::kPosesNpy,
           {s.futures, s.frames, s.objects, std::int64_t{scenes::Trajectory::kPoseSize}}, s.poses);
  WriteNpy(dir / dataset::kTracksNpy, DType::kFloat32, {s.futures, s.frames, g, g, 2},
           s.tracks.data());
  WriteNpy(dir / dataset::kVisibleNpy, DType::kUInt8, {s.futures, s.frames, g, g},
           s.visible.data());
  SceneRecord record = std::move(s.record);
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    record.files[fs::relative(entry.path(), dir).generic_string()] = Sha256File(entry.path());
  }
  staging.CommitTo(dataset::SceneDir(config_.out, config_.split, record.id));
  return record;
}

}  // namespace ft::generator
