#pragma once
// Internal to render/: the OpenGL 3.3 core entry points the renderer uses, loaded at run time
// through OSMesaGetProcAddress (the process never links libGL or libOSMesa; see
// render/osmesa_context.h). Include only from render/*.cc: it pulls in <GL/glcorearb.h>.
#include <GL/glcorearb.h>

#include <string>

namespace ft::render {

// X(type, member, "glName") for every function used.
#define FT_GL_FUNCTIONS(X)                                                                  \
  X(PFNGLGETERRORPROC, GetError, "glGetError")                                              \
  X(PFNGLGETSTRINGPROC, GetString, "glGetString")                                           \
  X(PFNGLGETINTEGERVPROC, GetIntegerv, "glGetIntegerv")                                     \
  X(PFNGLENABLEPROC, Enable, "glEnable")                                                    \
  X(PFNGLDISABLEPROC, Disable, "glDisable")                                                 \
  X(PFNGLVIEWPORTPROC, Viewport, "glViewport")                                              \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv, "glClearBufferfv")                               \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv, "glClearBufferuiv")                            \
  X(PFNGLDEPTHFUNCPROC, DepthFunc, "glDepthFunc")                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask, "glDepthMask")                                           \
  X(PFNGLCOLORMASKPROC, ColorMask, "glColorMask")                                           \
  X(PFNGLFRONTFACEPROC, FrontFace, "glFrontFace")                                           \
  X(PFNGLCULLFACEPROC, CullFace, "glCullFace")                                              \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset, "glPolygonOffset")                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei, "glPixelStorei")                                     \
  X(PFNGLREADPIXELSPROC, ReadPixels, "glReadPixels")                                        \
  X(PFNGLREADBUFFERPROC, ReadBuffer, "glReadBuffer")                                        \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer, "glDrawBuffer")                                        \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers, "glDrawBuffers")                                     \
  X(PFNGLFINISHPROC, Finish, "glFinish")                                                    \
  X(PFNGLGENBUFFERSPROC, GenBuffers, "glGenBuffers")                                        \
  X(PFNGLBINDBUFFERPROC, BindBuffer, "glBindBuffer")                                        \
  X(PFNGLBUFFERDATAPROC, BufferData, "glBufferData")                                        \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, "glDeleteBuffers")                               \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays, "glGenVertexArrays")                         \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray, "glBindVertexArray")                         \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays, "glDeleteVertexArrays")                \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray, "glEnableVertexAttribArray") \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer, "glVertexAttribPointer")             \
  X(PFNGLCREATESHADERPROC, CreateShader, "glCreateShader")                                  \
  X(PFNGLSHADERSOURCEPROC, ShaderSource, "glShaderSource")                                  \
  X(PFNGLCOMPILESHADERPROC, CompileShader, "glCompileShader")                               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv, "glGetShaderiv")                                     \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, "glGetShaderInfoLog")                      \
  X(PFNGLDELETESHADERPROC, DeleteShader, "glDeleteShader")                                  \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram, "glCreateProgram")                               \
  X(PFNGLATTACHSHADERPROC, AttachShader, "glAttachShader")                                  \
  X(PFNGLLINKPROGRAMPROC, LinkProgram, "glLinkProgram")                                     \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv, "glGetProgramiv")                                  \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, "glGetProgramInfoLog")                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram, "glUseProgram")                                        \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram, "glDeleteProgram")                               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, "glGetUniformLocation")                \
  X(PFNGLUNIFORM1IPROC, Uniform1i, "glUniform1i")                                           \
  X(PFNGLUNIFORM1FPROC, Uniform1f, "glUniform1f")                                           \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui, "glUniform1ui")                                        \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv, "glUniform2fv")                                        \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv, "glUniform3fv")                                        \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv, "glUniform4fv")                                        \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv, "glUniformMatrix3fv")                      \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv, "glUniformMatrix4fv")                      \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers, "glGenFramebuffers")                         \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer, "glBindFramebuffer")                         \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer, "glFramebufferRenderbuffer") \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D, "glFramebufferTexture2D")          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus, "glCheckFramebufferStatus")    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers, "glDeleteFramebuffers")                \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers, "glGenRenderbuffers")                      \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer, "glBindRenderbuffer")                      \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage, "glRenderbufferStorage")             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample,                \
    "glRenderbufferStorageMultisample")                                                     \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers, "glDeleteRenderbuffers")             \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer, "glBlitFramebuffer")                         \
  X(PFNGLGENTEXTURESPROC, GenTextures, "glGenTextures")                                     \
  X(PFNGLBINDTEXTUREPROC, BindTexture, "glBindTexture")                                     \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D, "glTexImage2D")                                        \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri, "glTexParameteri")                               \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv, "glTexParameterfv")                            \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture, "glActiveTexture")                               \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures, "glDeleteTextures")                            \
  X(PFNGLDRAWELEMENTSPROC, DrawElements, "glDrawElements")                                  \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex, "glDrawElementsBaseVertex")

// The loaded function table. Entries dispatch to the context current on the calling thread.
struct GlApi {
#define FT_GL_DECLARE(type, member, name) type member = nullptr;
  FT_GL_FUNCTIONS(FT_GL_DECLARE)
#undef FT_GL_DECLARE
};

// Throws ft::Error "render::<where>: GL error 0x... " if glGetError() reports one.
void CheckGlError(const GlApi& gl, const char* where);

}  // namespace ft::render
