#include "render/osmesa_context.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>

#include "core/error.h"
#include "render/gl_api.h"

namespace ft::render {
namespace {

// The part of <GL/osmesa.h> we use (it cannot be included next to <GL/glcorearb.h>).
constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaStencilBits = 0x31;
constexpr int kOsmesaAccumBits = 0x32;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36;
constexpr int kOsmesaContextMinorVersion = 0x37;
constexpr int kOsmesaRgba = 0x1908;  // GL_RGBA

using CreateContextAttribsFn = void* (*)(const int* attribs, void* share);
using DestroyContextFn = void (*)(void* ctx);
using MakeCurrentFn = unsigned char (*)(void* ctx, void* buffer, unsigned type, int width,
                                        int height);
using GetProcAddressFn = void (*(*)(const char* name))();

struct OsmesaLibrary {
  void* handle = nullptr;
  CreateContextAttribsFn create = nullptr;
  DestroyContextFn destroy = nullptr;
  MakeCurrentFn make_current = nullptr;
  GetProcAddressFn get_proc = nullptr;
};

std::mutex g_mutex;  // guards library loading and context creation
// loaded libraries by the name they were asked for; never unloaded (Mesa does not support it)
std::map<std::string, OsmesaLibrary>* g_libraries = new std::map<std::string, OsmesaLibrary>();
bool g_any_context = false;  // a context was created: LP_NUM_THREADS is fixed from now on

[[noreturn]] void Fail(const std::string& what) {
  throw Error("render::OsmesaContext::Create(): " + what);
}

// Loads `name` and its entry points (once); call with g_mutex held.
const OsmesaLibrary* LoadLibrary(const std::string& name) {
  const auto it = g_libraries->find(name);
  if (it != g_libraries->end()) return &it->second;
  dlerror();
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* err = dlerror();
    Fail("cannot load OSMesa library '" + name + "' (" + (err ? err : "unknown error") +
         "); install Mesa's off-screen renderer (Debian/Ubuntu: apt-get install libosmesa6)");
  }
  OsmesaLibrary lib;
  lib.handle = handle;
  auto sym = [&](const char* symbol) {
    void* p = dlsym(handle, symbol);
    if (p == nullptr) {
      dlclose(handle);
      Fail("'" + name + "' has no " + symbol + " (OSMesa older than 11.2?)");
    }
    return p;
  };
  lib.create = reinterpret_cast<CreateContextAttribsFn>(sym("OSMesaCreateContextAttribs"));
  lib.destroy = reinterpret_cast<DestroyContextFn>(sym("OSMesaDestroyContext"));
  lib.make_current = reinterpret_cast<MakeCurrentFn>(sym("OSMesaMakeCurrent"));
  lib.get_proc = reinterpret_cast<GetProcAddressFn>(sym("OSMesaGetProcAddress"));
  return &g_libraries->emplace(name, lib).first->second;
}

}  // namespace

void CheckGlError(const GlApi& gl, const char* where) {
  const GLenum err = gl.GetError();
  if (err != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(err));
    throw Error(std::string("render::") + where + ": OpenGL error " + code);
  }
}

int RasterizerThreadsFor(int workers) { return workers > 1 ? workers : 0; }

std::unique_ptr<OsmesaContext> OsmesaContext::Create(const OsmesaOptions& options) {
  std::lock_guard<std::mutex> lock(g_mutex);
  const OsmesaLibrary* library = LoadLibrary(options.library);

  // llvmpipe reads LP_NUM_THREADS when the process's first context creates its screen
  if (!g_any_context && options.rasterizer_threads >= 0 &&
      std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(options.rasterizer_threads).c_str(), 0);
  }

  // a core-profile context without window-system depth/stencil (we render to FBOs)
  const int attribs[] = {kOsmesaFormat,
                         kOsmesaRgba,
                         kOsmesaDepthBits,
                         0,
                         kOsmesaStencilBits,
                         0,
                         kOsmesaAccumBits,
                         0,
                         kOsmesaProfile,
                         kOsmesaCoreProfile,
                         kOsmesaContextMajorVersion,
                         options.gl_major,
                         kOsmesaContextMinorVersion,
                         options.gl_minor,
                         0};
  std::unique_ptr<OsmesaContext> ctx(new OsmesaContext());
  ctx->library_ = library;
  ctx->context_ = library->create(attribs, nullptr);
  if (ctx->context_ == nullptr) {
    Fail("OSMesaCreateContextAttribs failed for an OpenGL " + std::to_string(options.gl_major) +
         "." + std::to_string(options.gl_minor) + " core-profile context");
  }
  g_any_context = true;
  if (!library->make_current(ctx->context_, ctx->dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
    Fail("OSMesaMakeCurrent failed");
  }

  // GL entry points
  ctx->gl_ = std::make_unique<GlApi>();
  GlApi& gl = *ctx->gl_;
#define FT_GL_LOAD(type, member, name)                         \
  gl.member = reinterpret_cast<type>(library->get_proc(name)); \
  if (gl.member == nullptr) Fail(std::string("no OpenGL entry point ") + name);
  FT_GL_FUNCTIONS(FT_GL_LOAD)
#undef FT_GL_LOAD

  auto str = [&](GLenum e) {
    const GLubyte* s = gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  ctx->renderer_ = str(GL_RENDERER);
  ctx->version_ = str(GL_VERSION);
  gl.GetIntegerv(GL_MAX_SAMPLES, &ctx->max_samples_);
  gl.GetError();  // clear anything left over from creation
  return ctx;
}

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) static_cast<const OsmesaLibrary*>(library_)->destroy(context_);
}

void OsmesaContext::MakeCurrent() {
  const auto* library = static_cast<const OsmesaLibrary*>(library_);
  if (!library->make_current(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
    throw Error("render::OsmesaContext::MakeCurrent(): OSMesaMakeCurrent failed");
  }
}

}  // namespace ft::render
