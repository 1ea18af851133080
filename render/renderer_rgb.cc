// The Renderer's picture: the shaded pass into the multisampled target, its resolve and
// readback.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "render/renderer.h"
#include "render/renderer_gl.h"

namespace ft::render {

void Renderer::RenderRgb(const std::vector<Pose>& poses, std::vector<std::uint8_t>* rgb) {
  CheckPoses(poses, "RenderRgb()");
  FT_CHECK(rgb != nullptr);
  UpdateModels(poses);
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  gl.BindVertexArray(g.vao);

  if (shadows_ && !objects_.empty()) RenderShadowMap(poses);

  // shaded pass into the multisampled sRGB target (shaders output linear colour)
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.msaa_fbo);
  gl.Viewport(0, 0, g.width, g.height);
  const float background[4] = {static_cast<float>(options_.background_srgb[0]),
                               static_cast<float>(options_.background_srgb[1]),
                               static_cast<float>(options_.background_srgb[2]), 1.0f};
  gl.ClearBufferfv(GL_COLOR, 0, background);
  const float one = 1.0f;
  gl.ClearBufferfv(GL_DEPTH, 0, &one);
  gl.Enable(GL_CULL_FACE);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, g.shadow_texture);
  auto draw_shaded = [&](const Gl::Shaded& p, const ObjectDraw& d) {
    gl.UniformMatrix4fv(p.u_model, 1, GL_FALSE, d.model.data());
    gl.UniformMatrix3fv(p.u_normal_matrix, 1, GL_FALSE, d.normal_matrix.data());
    gl.Uniform3fv(p.u_albedo, 1, d.albedo_linear.data());
    if (p.u_metallic >= 0) gl.Uniform1f(p.u_metallic, d.metallic);
    if (p.u_eye >= 0) gl.Uniform3fv(p.u_eye, 1, d.eye.data());
    g.Draw(d.proxy);
  };
  Eigen::Matrix4f shadow_matrix = Eigen::Matrix4f::Identity();
  shadow_matrix.topLeftCorner<3, 3>() *= 0.5f;
  shadow_matrix.topRightCorner<3, 1>().setConstant(0.5f);
  shadow_matrix = shadow_matrix * light_view_projection_;  // world -> [0, 1]^3 of the map
  // meshes, then the sphere and cylinder impostors (renderer_gl.h, Gl::ShadedFor)
  for (int kind = 0; kind < 3; ++kind) {
    const Gl::Shaded& p = g.ShadedFor(kind);
    bool bound = false;
    for (const ObjectDraw& d : objects_) {
      if (d.impostor != kind) continue;
      if (!bound) {
        gl.UseProgram(p.program);
        gl.UniformMatrix4fv(p.u_shadow_matrix, 1, GL_FALSE, shadow_matrix.data());
      }
      bound = true;
      draw_shaded(p, d);
    }
  }
  // the sun's shadows on the floor: the objects flattened onto it along the sun's rays, drawn
  // in the floor's colour without sunlight, just in front of the floor (both sides: the
  // flattened mesh has no orientation); objects hide them by depth. Drawn before the floor and
  // with a strict depth test, so each shadowed pixel is shaded once (the coplanar layers
  // behind the first fail early z) and the floor is not shaded under them
  if (shadows_) {
    gl.UseProgram(g.floor_shadow.program);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(-1.0f, -4.0f);
    for (const ObjectDraw& d : objects_) {
      gl.UniformMatrix4fv(g.floor_shadow.u_model, 1, GL_FALSE, d.model.data());
      g.Draw(d.mesh);
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.Enable(GL_CULL_FACE);
  }
  // the floor last: objects and shadows hide many of its fragments before they are shaded
  if (g.floor_index_count > 0) {
    gl.UseProgram(g.floor_lit.program);
    gl.BindVertexArray(g.floor_vao);
    gl.Disable(GL_CULL_FACE);
    gl.DrawElements(GL_TRIANGLES, g.floor_index_count, GL_UNSIGNED_INT, nullptr);
    gl.BindVertexArray(g.vao);
  } else {
    gl.UseProgram(g.floor.program);
    draw_shaded(g.floor, floor_);
  }

  ReadBackRgb(rgb);
}

// Resolves the multisampled target and reads it back (row 0 = top image row, see Camera).
void Renderer::ReadBackRgb(std::vector<std::uint8_t>* rgb) {
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, g.msaa_fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
  gl.BlitFramebuffer(0, 0, g.width, g.height, 0, 0, g.width, g.height, GL_COLOR_BUFFER_BIT,
                     GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  // RGBA matches the buffer's format (a plain copy in Mesa, where GL_RGB takes a generic
  // conversion path); the alpha bytes are dropped here
  const std::size_t pixels = static_cast<std::size_t>(g.width) * g.height;
  rgba_.resize(pixels * 4);
  gl.ReadPixels(0, 0, g.width, g.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  rgb->resize(pixels * 3);
  std::uint8_t* out = rgb->data();
  const std::uint8_t* in = rgba_.data();
  for (std::size_t i = 0; i < pixels; ++i) {
    out[3 * i] = in[4 * i];
    out[3 * i + 1] = in[4 * i + 1];
    out[3 * i + 2] = in[4 * i + 2];
  }
  CheckGlError(gl, "Renderer::RenderRgb()");
}

}  // namespace ft::render
