#include "generator/scene_generator.h"

#include <algorithm>
#include <atomic>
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

OrderedJson FutureJson(int f, const sim::FutureRollout& r) {
  OrderedJson velocities = OrderedJson::array();
  for (const auto& v : r.velocities) velocities.push_back({v.x(), v.y(), v.z()});
  return {
      {"index", f}, {"seed", r.seed}, {"attempt", r.attempt}, {"initial_velocities", velocities}};
}

// How every PNG of a scene folder is encoded.
PngWriteOptions ScenePng() {
  PngWriteOptions png;
  png.compression_level = 1;
  return png;
}

std::uint64_t NextSceneSerial() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

SceneInProgress::SceneInProgress(const GenerateConfig& config, const scenes::PresetConfig& preset,
                                 const std::vector<scenes::ShapeOption>& pool, int index)
    : serial_(NextSceneSerial()) {
  dataset::SceneEntry& record = arrays_.record;
  record.index = index;
  record.id = dataset::SceneId(index);
  record.seed = SceneSeed(config.seed, config.split, static_cast<std::uint64_t>(index));
  // the initial state shared by every future
  scene_ = scenes::SampleScene(preset, pool, record.seed);
  record.objects = static_cast<int>(scene_.objects.size());
  record.placement_attempt = scene_.placement_attempt;

  SceneArrays& a = arrays_;
  a.futures = config.futures;
  a.frames = scene_.timing.frames;
  a.objects = record.objects;
  a.grid = config.grid;
  a.width = scene_.camera.width;
  a.height = scene_.camera.height;
  const std::size_t ft = static_cast<std::size_t>(a.futures) * a.frames;
  const std::size_t gg = static_cast<std::size_t>(a.grid) * a.grid;
  a.poses.resize(ft * a.objects * scenes::Trajectory::kPoseSize);
  a.tracks.resize(ft * gg * 2);
  a.visible.resize(ft * gg);
  future_records_.resize(a.futures);
  rejections_.resize(a.futures);
}

SceneArrays SceneInProgress::Finish() {
  SceneArrays out = std::move(arrays_);
  // the rejections of every future, by fault name in the simulator's order ("none" left out)
  std::array<int, sim::kRolloutFaultCount> rejected{};
  for (const auto& r : rejections_) {
    for (int k = 0; k < sim::kRolloutFaultCount; ++k) rejected[k] += r[k];
  }
  for (int k = 1; k < sim::kRolloutFaultCount; ++k) {
    out.record.rejected_futures.emplace_back(
        sim::RolloutFaultName(static_cast<sim::RolloutFault>(k)), rejected[k]);
  }
  out.scene_json = scenes::ToJson(scene_);
  OrderedJson futures = OrderedJson::array();
  for (OrderedJson& f : future_records_) futures.push_back(std::move(f));
  out.scene_json["futures"] = std::move(futures);
  return out;
}

void SceneWorker::MakeFuture(SceneInProgress& s, int f, const FutureFramesSink& sink) {
  if (renderer_scene_ != s.serial_) {
    renderer_->BeginScene(s.scene_);
    renderer_scene_ = s.serial_;
  }
  const Outputs& outputs = config_.outputs;
  const sim::FutureRollout r = sim::RollOutFuture(*engine_, s.scene_, f, sim::RolloutLimits{},
                                                  config_.max_future_attempts, 0, outputs.events);
  s.rejections_[f] = r.rejections;
  s.future_records_[f] = FutureJson(f, r);
  SceneArrays& a = s.arrays_;
  const std::vector<double>& pose_values = r.trajectory.data();
  const std::size_t per_future = a.poses.size() / a.futures;
  FT_CHECK_MSG(pose_values.size() == per_future, "future " << f << ": " << pose_values.size()
                                                           << " pose values, expected "
                                                           << per_future);
  std::copy(pose_values.begin(), pose_values.end(), a.poses.begin() + f * per_future);

  // the frame-0 picture and mask once per scene; every frame's where frames "all" keeps
  // them or the depth and flow (made from the label buffers, camera z included) are asked for
  const bool all_frames = config_.frames == dataset::FramesKept::kAll;
  const bool depth_flow = outputs.depth || outputs.flow;
  const render::FrameSet first = f == 0 ? render::FrameSet::kFirst : render::FrameSet::kNone;
  render::RolloutPasses passes;
  passes.rgb = all_frames && outputs.rgb ? render::FrameSet::kAll : first;
  passes.labels = (all_frames && outputs.mask) || depth_flow ? render::FrameSet::kAll : first;
  passes.label_depth = depth_flow;
  render::RenderedRollout& rendered = *rendered_;
  renderer_->RenderRollout(r.trajectory, passes, &rendered);
  const std::size_t xy = a.tracks.size() / a.futures, vis = a.visible.size() / a.futures;
  FT_CHECK(rendered.tracks.xy.size() == xy && rendered.tracks.visible.size() == vis);
  std::copy(rendered.tracks.xy.begin(), rendered.tracks.xy.end(), a.tracks.begin() + f * xy);
  std::copy(rendered.tracks.visible.begin(), rendered.tracks.visible.end(),
            a.visible.begin() + f * vis);
  if (f == 0) {
    // frame 0 is shared by every future: the conditioning image and its mask
    a.image = rendered.frames[0].rgb;
    a.mask = rendered.frames[0].ids;
    a.query_objects = rendered.tracks.query_objects;
  }
  if (sink) sink(f, r, rendered);
}

SceneArrays SceneWorker::Compute(int index, const FutureFramesSink& sink) {
  SceneInProgress scene(config_, preset_, pool_, index);
  for (int f = 0; f < scene.futures(); ++f) MakeFuture(scene, f, sink);
  return scene.Finish();
}

SceneWrite::SceneWrite(const GenerateConfig& config, const scenes::PresetConfig& preset,
                       const std::vector<scenes::ShapeOption>& pool, int index)
    : config_(config),
      staging_(dataset::SceneStagingDir(config.out, config.split, dataset::SceneId(index))),
      scene_(config, preset, pool, index),
      remaining_(scene_.futures()) {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) {
    throw IoError("generator::SceneWrite: cannot create '" + staging_.string() +
                  "': " + ec.message());
  }
}

SceneWrite::~SceneWrite() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

bool SceneWrite::FutureDone() { return remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1; }

dataset::SceneEntry SceneWrite::Commit() {
  SceneArrays s = scene_.Finish();
  const fs::path& dir = staging_;
  const RecordChecksumsOfWrites recording(&checksums_);
  const PngWriteOptions png = ScenePng();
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
  dataset::SceneEntry record = std::move(s.record);
  // every file in the folder, with the checksum of what was written (read back only for a
  // file not written through WriteFileAtomic); names taken lexically (fs::relative would
  // resolve every component of both paths)
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    record.sha256[entry.path().lexically_relative(dir).generic_string()] =
        checksums_.Of(entry.path());
  }
  CommitDirectory(dir, dataset::SceneDir(config_.out, config_.split, record.id));
  committed_ = true;
  return record;
}

void SceneWorker::WriteFuture(SceneWrite& scene, int f) {
  const fs::path& dir = scene.dir();
  const RecordChecksumsOfWrites recording(&scene.checksums());
  const PngWriteOptions png = ScenePng();
  // every frame's PNGs (frames "all") and the optional outputs go to disk as they are made
  const bool all_frames = config_.frames == dataset::FramesKept::kAll;
  const Outputs& outputs = config_.outputs;
  MakeFuture(scene.scene(), f,
             [&](int, const sim::FutureRollout& r, const render::RenderedRollout& rendered) {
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
}

}  // namespace ft::generator
