#include "render/rollout_renderer.h"

#include <cstring>

#include "core/error.h"
#include "render/pose.h"

namespace ft::render {

RolloutRenderer::RolloutRenderer(const RolloutRendererOptions& options) : options_(options) {
  context_ = OsmesaContext::Create(options.osmesa);
  meshes_ = std::make_unique<MeshLibrary>(options.mesh);
  renderer_ = std::make_unique<Renderer>(*context_, *meshes_, options.render);
}

RolloutRenderer::~RolloutRenderer() {
  // GL objects go first, while the context is still alive (and current)
  context_->MakeCurrent();
  renderer_.reset();
}

void RolloutRenderer::BeginScene(const scenes::SceneSpec& scene) {
  scene_ = nullptr;
  frame0_key_.clear();
  frame0_points_.reset();
  frame0_frame_.reset();
  ValidateTracks(options_.tracks, scene.camera.width, scene.camera.height, 2);
  meshes_->SetSceneMeshes(scene);
  renderer_->BeginScene(scene);
  scene_ = &scene;
}

void RolloutRenderer::CheckTrajectory(const scenes::Trajectory& trajectory, const char* fn) const {
  if (scene_ == nullptr) {
    throw InputError(std::string("render::RolloutRenderer::") + fn +
                     ": no scene (call BeginScene() first)");
  }
  if (trajectory.objects() != static_cast<int>(scene_->objects.size())) {
    throw InputError(std::string("render::RolloutRenderer::") + fn + ": trajectory has " +
                     std::to_string(trajectory.objects()) + " objects, the scene " +
                     std::to_string(scene_->objects.size()));
  }
  if (trajectory.frames() < 1) {
    throw InputError(std::string("render::RolloutRenderer::") + fn + ": empty trajectory");
  }
}

void RolloutRenderer::KeyFrameZeroCache(const scenes::Trajectory& trajectory) {
  const std::size_t n =
      static_cast<std::size_t>(trajectory.objects()) * scenes::Trajectory::kPoseSize;
  const bool same = frame0_key_.size() == n &&
                    (n == 0 || std::memcmp(frame0_key_.data(), trajectory.data().data(),
                                           n * sizeof(double)) == 0);
  if (same) return;
  frame0_key_.assign(trajectory.data().begin(), trajectory.data().begin() + n);
  frame0_points_.reset();
  frame0_frame_.reset();
}

void RolloutRenderer::RenderFrame(const scenes::Trajectory& trajectory, int t, bool rgb,
                                  bool labels, bool label_depth, Frame* out) {
  CheckTrajectory(trajectory, "RenderFrame()");
  if (t < 0 || t >= trajectory.frames()) {
    throw InputError("render::RolloutRenderer::RenderFrame(): frame " + std::to_string(t) +
                     " of a " + std::to_string(trajectory.frames()) + "-frame trajectory");
  }
  FT_CHECK(out != nullptr);
  if (!rgb) out->rgb.clear();
  if (!labels) out->ids.clear();
  if (!labels || !label_depth) out->depth.clear();
  if (!rgb && !labels) return;
  // frame 0 of a scene is shared by all its futures: reuse what the cache holds of it when
  // the poses match bit for bit
  bool need_rgb = rgb, need_labels = labels;
  if (t == 0) {
    KeyFrameZeroCache(trajectory);
    if (frame0_frame_) {
      if (rgb && !frame0_frame_->rgb.empty()) {
        out->rgb = frame0_frame_->rgb;
        need_rgb = false;
      }
      if (labels && !frame0_frame_->ids.empty() &&
          (!label_depth || !frame0_frame_->depth.empty())) {
        out->ids = frame0_frame_->ids;
        if (label_depth) out->depth = frame0_frame_->depth;
        need_labels = false;
      }
    }
    if (!need_rgb && !need_labels) return;
  }
  const std::vector<Pose> poses = PosesAt(trajectory, t);
  if (need_rgb) renderer_->RenderRgb(poses, &out->rgb);
  if (need_labels) renderer_->RenderLabels(poses, &out->ids, label_depth ? &out->depth : nullptr);
  if (t == 0) {
    if (!frame0_frame_) frame0_frame_.emplace();
    if (need_rgb) frame0_frame_->rgb = out->rgb;
    if (need_labels) {
      frame0_frame_->ids = out->ids;
      frame0_frame_->depth = out->depth;
    }
  }
}

const QueryPoints& RolloutRenderer::FrameZeroQueryPoints(const scenes::Trajectory& trajectory) {
  CheckTrajectory(trajectory, "FrameZeroQueryPoints()");
  KeyFrameZeroCache(trajectory);
  if (!frame0_points_) {
    frame0_points_ = CastQueryPoints(renderer_->camera(), *scene_, *meshes_, PosesAt(trajectory, 0),
                                     options_.tracks);
  }
  return *frame0_points_;
}

Tracks RolloutRenderer::ComputeTracks(const scenes::Trajectory& trajectory) {
  CheckTrajectory(trajectory, "ComputeTracks()");
  const QueryPoints& points = FrameZeroQueryPoints(trajectory);
  return render::ComputeTracks(camera(), *scene_, *meshes_, points, trajectory, options_.tracks);
}

void RolloutRenderer::RenderRollout(const scenes::Trajectory& trajectory,
                                    const RolloutPasses& passes, RenderedRollout* out) {
  CheckTrajectory(trajectory, "RenderRollout()");
  FT_CHECK(out != nullptr);
  ValidateTracks(options_.tracks, camera().width(), camera().height(), trajectory.frames());
  out->width = camera().width();
  out->height = camera().height();
  out->frames.resize(trajectory.frames());
  auto selects = [](FrameSet set, int t) {
    return set == FrameSet::kAll || (set == FrameSet::kFirst && t == 0);
  };
  for (int t = 0; t < trajectory.frames(); ++t) {
    RenderFrame(trajectory, t, selects(passes.rgb, t), selects(passes.labels, t),
                passes.label_depth, &out->frames[t]);
  }
  out->tracks = ComputeTracks(trajectory);
}

const scenes::SceneSpec& RolloutRenderer::scene() const {
  FT_CHECK_MSG(scene_ != nullptr, "RolloutRenderer::scene() before BeginScene()");
  return *scene_;
}

std::string RolloutRenderer::renderer_info() const {
  return context_->renderer() + " / " + context_->version();
}

}  // namespace ft::render
