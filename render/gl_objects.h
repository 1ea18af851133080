#pragma once
// Internal to render/: building and checking GL objects (programs from GLSL sources,
// framebuffer completeness). Include only from render/*.cc: it pulls in <GL/glcorearb.h>.
#include <vector>

#include "render/gl_api.h"

namespace ft::render {

// Compiles `vertex` and `fragment` (each the concatenation of its sources) and links them into
// a program; the shader objects are deleted once linked. Throws ft::Error "<where>: cannot
// compile <name> shader: <log>" or "<where>: cannot link <name> program: <log>".
GLuint LinkProgram(const GlApi& gl, const std::vector<const char*>& vertex,
                   const std::vector<const char*>& fragment, const char* name, const char* where);

// Throws ft::Error "render::Renderer: <name> framebuffer incomplete (0x...)" unless the bound
// GL_FRAMEBUFFER is complete.
void CheckFramebuffer(const GlApi& gl, const char* name);

}  // namespace ft::render
