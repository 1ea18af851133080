// The Renderer's label pass: instance ids and linear depth at pixel centres, single-sample,
// unshaded; spheres and cylinders as exact ray-cast impostors.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/renderer.h"
#include "render/renderer_gl.h"

namespace ft::render {

void Renderer::RenderLabels(const std::vector<Pose>& poses, std::vector<std::uint8_t>* ids,
                            std::vector<float>* depth) {
  CheckPoses(poses, "RenderLabels()");
  UpdateModels(poses);
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  gl.BindVertexArray(g.vao);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.label_fbo);
  gl.Viewport(0, 0, g.width, g.height);
  // the camera-z attachment is written only when asked for (the ids alone are the masks)
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(depth != nullptr ? 2 : 1, draw_buffers);
  const GLuint zero_id[4] = {0, 0, 0, 0};
  const float zero_depth[4] = {0, 0, 0, 0};
  const float one = 1.0f;
  gl.ClearBufferuiv(GL_COLOR, 0, zero_id);
  if (depth != nullptr) gl.ClearBufferfv(GL_COLOR, 1, zero_depth);
  gl.ClearBufferfv(GL_DEPTH, 0, &one);
  gl.Enable(GL_CULL_FACE);
  // meshes, then sphere and cylinder impostors (exact surfaces, gl_FragDepth), then the floor
  auto draw = [&](const Gl::Label& p, const ObjectDraw& d, unsigned id) {
    const Eigen::Matrix4f mvp = view_projection_ * d.model;
    gl.UniformMatrix4fv(p.u_mvp, 1, GL_FALSE, mvp.data());
    gl.Uniform1ui(p.u_id, id);
    if (p.u_eye >= 0) gl.Uniform3fv(p.u_eye, 1, d.eye.data());
    g.Draw(d.proxy);
  };
  const Gl::Label* program = nullptr;
  ForEachObjectByKind(
      [&](int kind) {
        program = &g.LabelFor(kind);
        gl.UseProgram(program->program);
      },
      [&](std::size_t i) { draw(*program, objects_[i], static_cast<unsigned>(i + 1)); });
  gl.UseProgram(g.label.program);
  draw(g.label, floor_, 0);

  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  if (ids != nullptr) {
    ids->resize(n);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(0, 0, g.width, g.height, GL_RED_INTEGER, GL_UNSIGNED_BYTE, ids->data());
  }
  if (depth != nullptr) {
    depth->resize(n);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl.ReadPixels(0, 0, g.width, g.height, GL_RED, GL_FLOAT, depth->data());
  }
  CheckGlError(gl, "Renderer::RenderLabels()");
}

}  // namespace ft::render
