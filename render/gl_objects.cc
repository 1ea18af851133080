#include "render/gl_objects.h"

#include <string>

#include "core/error.h"

namespace ft::render {
namespace {

// Throws ft::Error "<failure><info log>" after deleting `object`, unless its `status` is set.
// Shaders and programs query status and log and are deleted through functions of the same
// signatures.
void CheckBuilt(GLuint object, GLenum status, PFNGLGETSHADERIVPROC get_status,
                PFNGLGETSHADERINFOLOGPROC get_log, PFNGLDELETESHADERPROC remove,
                const std::string& failure) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  char log[2048] = {0};
  get_log(object, sizeof(log) - 1, nullptr, log);
  remove(object);
  throw Error(failure + log);
}

GLuint CompileShader(const GlApi& gl, GLenum type, const std::vector<const char*>& sources,
                     const char* name, const char* where) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  gl.CompileShader(shader);
  CheckBuilt(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, gl.DeleteShader,
             std::string(where) + ": cannot compile " + name + " shader: ");
  return shader;
}

}  // namespace

GLuint LinkProgram(const GlApi& gl, const std::vector<const char*>& vertex,
                   const std::vector<const char*>& fragment, const char* name, const char* where) {
  const GLuint vs = CompileShader(gl, GL_VERTEX_SHADER, vertex, name, where);
  const GLuint fs = CompileShader(gl, GL_FRAGMENT_SHADER, fragment, name, where);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  CheckBuilt(program, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, gl.DeleteProgram,
             std::string(where) + ": cannot link " + name + " program: ");
  return program;
}

void CheckFramebuffer(const GlApi& gl, const char* name) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(std::string("render::Renderer: ") + name + " framebuffer incomplete (0x" +
                std::to_string(status) + ")");
  }
}

}  // namespace ft::render
