#pragma once
// An offscreen OpenGL context from Mesa's OSMesa (llvmpipe: software rasterisation, no display,
// no GPU). Create one per worker thread; all rendering goes to framebuffer objects, so the
// context's own window-system buffer is a 1x1 dummy.
//
// libOSMesa is loaded with dlopen() on the first Create() rather than linked: a machine without
// it (or with a broken one) gets a clear ft::Error from Create() naming the library and how to
// install it, and every tool that never renders (verify, merge, run-benchmark score, ...) keeps
// working, instead of the whole executable failing at load time with a loader message. GL entry
// points are then fetched with OSMesaGetProcAddress, so no libGL is involved either.
//
// llvmpipe rasterises all contexts of one loaded library through one screen, one at a time
// (its rasteriser runs under a screen-wide lock), so worker threads with a context each would
// take turns. A context created while every loaded copy already has a live context therefore
// gets a copy of its own: the library file copied into an anonymous memory file and loaded
// from there (the loader maps it as a separate library with its own globals; its
// dependencies, libglapi and LLVM among them, are shared). Copies are reused once their
// contexts are gone.
//
// Verified on Mesa 22.3 (Debian 12): OSMesaCreateContextAttribs gives OpenGL 4.5 core-profile
// contexts; framebuffer objects with 4x MSAA colour/depth renderbuffers, R8UI and R32F colour
// attachments and 32-bit float depth buffers all work.
#include <memory>
#include <string>

namespace ft::render {

struct GlApi;

struct OsmesaOptions {
  // The shared library to load (a name for the dynamic loader's search, or a path).
  std::string library = "libOSMesa.so.8";
  // Requested core-profile version (the renderer needs 3.3).
  int gl_major = 3;
  int gl_minor = 3;
  // llvmpipe rasteriser threads per loaded copy of the library (Mesa's LP_NUM_THREADS; every
  // context of one copy shares its screen and rasteriser). 0 rasterises on the calling thread
  // under the screen's lock, the fastest with one context per copy (see own_rasterizer);
  // -1 keeps Mesa's default (one per core). Process-wide: read once, when the first context
  // is created; an LP_NUM_THREADS already in the environment wins.
  int rasterizer_threads = 0;
  // Give the context a rasteriser of its own: a context created while every loaded copy of
  // the library has a live context loads another copy (see the file comment), so contexts
  // used at once on several threads rasterise in parallel on their own threads; when no
  // copy can be loaded, it shares the least used one.
  bool own_rasterizer = true;
};

// Owns one OSMesa context. Not copyable or movable; use it from one thread at a time, and call
// MakeCurrent() on that thread before any GL work (Create() leaves it current on the creating
// thread).
class OsmesaContext {
 public:
  // Loads OSMesa (once per process), creates a core-profile context and makes it current.
  // Throws ft::Error "render::OsmesaContext::Create(): ..." if the library cannot be loaded,
  // lacks an entry point, or the context cannot be created or made current.
  static std::unique_ptr<OsmesaContext> Create(const OsmesaOptions& options = {});

  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds this context to the calling thread. Throws ft::Error on failure.
  void MakeCurrent();

  // The loaded GL entry points (internal to render/: see render/gl_api.h).
  const GlApi& gl() const { return *gl_; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile)
  // Mesa 22.3.6", for manifests.
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  // GL_MAX_SAMPLES.
  int max_samples() const { return max_samples_; }

 private:
  OsmesaContext() = default;

  const void* library_ = nullptr;                 // the loaded library's entry points
  std::string library_name_;                      // OsmesaOptions::library
  int library_copy_ = -1;                         // which loaded copy of it
  void* context_ = nullptr;                       // OSMesaContext
  unsigned char dummy_buffer_[4] = {0, 0, 0, 0};  // the 1x1 RGBA window-system buffer
  std::unique_ptr<GlApi> gl_;
  std::string renderer_;
  std::string version_;
  int max_samples_ = 0;
};

}  // namespace ft::render
