#include "render/osmesa_context.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <link.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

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

// guards library loading, copy assignment and context creation; recursive: a Create() that
// fails destroys its half-made context (which releases its copy) with the lock held
std::recursive_mutex g_mutex;

// The loaded copies of each library, by the name they were asked for; never unloaded (Mesa
// does not support it). Copy 0 is `name` itself; the others are byte copies of its file in
// anonymous memory files, which the loader maps as libraries of their own (their
// dependencies, libglapi and LLVM among them, are shared). Each copy has its own llvmpipe
// screen, so its own rasteriser and lock.
struct LoadedCopies {
  std::deque<OsmesaLibrary> copies;  // stable addresses
  std::vector<int> users;            // live contexts per copy
  std::string path;                  // the file copy 0 was loaded from
  bool no_more = false;              // a copy failed once: share the copies there are
};
std::map<std::string, LoadedCopies>* g_libraries = new std::map<std::string, LoadedCopies>();
bool g_any_context = false;  // a context was created: LP_NUM_THREADS is fixed from now on

[[noreturn]] void Fail(const std::string& what) {
  throw Error("render::OsmesaContext::Create(): " + what);
}

// The entry points of a loaded copy; nullopt (and the handle kept) if one is missing.
std::optional<OsmesaLibrary> EntryPoints(void* handle, std::string* missing) {
  OsmesaLibrary lib;
  lib.handle = handle;
  bool ok = true;
  auto sym = [&](const char* symbol) {
    void* p = dlsym(handle, symbol);
    if (p == nullptr && ok) {
      ok = false;
      *missing = symbol;
    }
    return p;
  };
  lib.create = reinterpret_cast<CreateContextAttribsFn>(sym("OSMesaCreateContextAttribs"));
  lib.destroy = reinterpret_cast<DestroyContextFn>(sym("OSMesaDestroyContext"));
  lib.make_current = reinterpret_cast<MakeCurrentFn>(sym("OSMesaMakeCurrent"));
  lib.get_proc = reinterpret_cast<GetProcAddressFn>(sym("OSMesaGetProcAddress"));
  if (!ok) return std::nullopt;
  return lib;
}

// Loads `name` as copy 0; throws on failure.
OsmesaLibrary LoadFirst(const std::string& name, std::string* path) {
  dlerror();
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* err = dlerror();
    Fail("cannot load OSMesa library '" + name + "' (" + (err ? err : "unknown error") +
         "); install Mesa's off-screen renderer (Debian/Ubuntu: apt-get install libosmesa6)");
  }
  std::string missing;
  std::optional<OsmesaLibrary> lib = EntryPoints(handle, &missing);
  if (!lib) {
    dlclose(handle);
    Fail("'" + name + "' has no " + missing + " (OSMesa older than 11.2?)");
  }
  link_map* map = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map != nullptr && map->l_name != nullptr) {
    *path = map->l_name;
  }
  return *lib;
}

// Loads another copy of the file at `path` from an anonymous memory file; nullopt if that
// is not possible here.
std::optional<OsmesaLibrary> LoadCopy(const std::string& path) {
  if (path.empty()) return std::nullopt;
  const int in = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return std::nullopt;
  const int fd = memfd_create("ft-osmesa-copy", MFD_CLOEXEC);
  bool copied = fd >= 0;
  char buffer[1 << 16];
  while (copied) {
    const ssize_t n = read(in, buffer, sizeof(buffer));
    if (n == 0) break;
    copied = n > 0 && write(fd, buffer, static_cast<std::size_t>(n)) == n;
  }
  close(in);
  void* handle = nullptr;
  if (copied)
    handle = dlopen(("/proc/self/fd/" + std::to_string(fd)).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (fd >= 0) close(fd);  // the mapping keeps the file alive
  if (handle == nullptr) return std::nullopt;
  std::string missing;
  return EntryPoints(handle, &missing);
}

// The copy of `name` a new context uses: one no live context uses, loading another when
// every copy is in use and `own_rasterizer` asks for it, else the least used. Call with
// g_mutex held.
std::pair<const OsmesaLibrary*, int> AcquireCopy(const std::string& name, bool own_rasterizer) {
  LoadedCopies& loaded = (*g_libraries)[name];
  if (loaded.copies.empty()) {
    loaded.copies.push_back(LoadFirst(name, &loaded.path));
    loaded.users.push_back(0);
  }
  int pick = 0;
  for (int i = 0; i < static_cast<int>(loaded.copies.size()); ++i) {
    if (loaded.users[i] < loaded.users[pick]) pick = i;
  }
  if (loaded.users[pick] > 0 && own_rasterizer && !loaded.no_more) {
    if (std::optional<OsmesaLibrary> copy = LoadCopy(loaded.path)) {
      loaded.copies.push_back(*copy);
      loaded.users.push_back(0);
      pick = static_cast<int>(loaded.copies.size()) - 1;
    } else {
      loaded.no_more = true;
    }
  }
  ++loaded.users[pick];
  return {&loaded.copies[pick], pick};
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

std::unique_ptr<OsmesaContext> OsmesaContext::Create(const OsmesaOptions& options) {
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  // llvmpipe reads LP_NUM_THREADS when a copy's first context creates its screen
  if (!g_any_context && options.rasterizer_threads >= 0 &&
      std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(options.rasterizer_threads).c_str(), 0);
  }
  const auto [library, copy] = AcquireCopy(options.library, options.own_rasterizer);
  std::unique_ptr<OsmesaContext> ctx(new OsmesaContext());
  ctx->library_ = library;
  ctx->library_name_ = options.library;
  ctx->library_copy_ = copy;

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
  std::lock_guard<std::recursive_mutex> lock(g_mutex);
  if (library_copy_ >= 0) --(*g_libraries)[library_name_].users[library_copy_];
}

void OsmesaContext::MakeCurrent() {
  const auto* library = static_cast<const OsmesaLibrary*>(library_);
  if (!library->make_current(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
    throw Error("render::OsmesaContext::MakeCurrent(): OSMesaMakeCurrent failed");
  }
}

}  // namespace ft::render
