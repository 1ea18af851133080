// The Renderer's shadow pass: the sun's depth map of the objects, for the shaded pass.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "render/renderer.h"
#include "render/renderer_gl.h"

namespace ft::render {

// Objects only (nothing lies below the floor), no culling, slope-scaled offset; the
// orthographic box is fitted to the casters' bounding spheres, so the map's resolution goes
// where shadows are (receivers outside the box have no caster above them: lit).
void Renderer::RenderShadowMap(const std::vector<Pose>& poses) {
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Eigen::Vector3d c = light_from_world_ * poses[i].position;
    const double r = objects_[i].bounding_radius;
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(r));
  }
  lo.z() -= 1.0;  // depth margin (receivers beyond the box are clamped to its far plane)
  hi.z() += 1.0;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  for (int a = 0; a < 3; ++a) {
    ortho(a, a) = 2.0 / (hi[a] - lo[a]);
    ortho(a, 3) = -(hi[a] + lo[a]) / (hi[a] - lo[a]);
  }
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = light_from_world_;
  light_view_projection_ = (ortho * view).cast<float>();
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.shadow_fbo);
  gl.Viewport(0, 0, options_.shadow_map_size, options_.shadow_map_size);
  const float one = 1.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &one);
  gl.UseProgram(g.shadow_program);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(1.5f, 2.0f);
  for (const ObjectDraw& d : objects_) {
    const Eigen::Matrix4f mvp = light_view_projection_ * d.model;
    gl.UniformMatrix4fv(g.u_light_mvp, 1, GL_FALSE, mvp.data());
    g.Draw(d.mesh);
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace ft::render
