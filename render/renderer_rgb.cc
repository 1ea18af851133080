// The Renderer's picture: the shaded pass into the (multisampled) target, its resolve and
// readback, and the edge smoothing that replaces multisampling when it is off.
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/error.h"
#include "render/renderer.h"
#include "render/renderer_gl.h"

namespace ft::render {
namespace {

constexpr int kEdgeMinContrast = 12;  // luma range (of 255) below which nothing is smoothed
constexpr int kEdgeSearch = 10;       // pixels searched along an edge, each way

// How far (in 1/256) pixel i, at an edge, is blended towards its neighbour across the edge:
// the coverage that pixel's share of an aliased step would have had, estimated from its
// distance to the nearer end of the step (found by walking along the edge while the pair of
// pixels straddling it keeps its luma), at least a sub-pixel term for features a pixel wide.
int EdgeBlend(const std::uint8_t* luma, int width, int height, int x, int y, bool along_x,
              int across, int range) {
  const std::size_t i = static_cast<std::size_t>(y) * width + x;
  const int c = luma[i];
  const int other = luma[i + across];
  const int pair = c + other;  // twice the luma at the edge
  const int grad = std::abs(other - c);
  const std::ptrdiff_t along = along_x ? 1 : width;
  const int limit[2] = {along_x ? x : y, along_x ? width - 1 - x : height - 1 - y};
  int distance[2] = {kEdgeSearch + 1, kEdgeSearch + 1};
  int end_pair[2] = {pair, pair};
  for (int side = 0; side < 2; ++side) {
    const std::ptrdiff_t dir = side == 0 ? -along : along;
    for (int d = 1; d <= std::min(kEdgeSearch, limit[side]); ++d) {
      const std::size_t p = i + dir * d;
      const int here = luma[p] + luma[p + across];
      if (2 * std::abs(here - pair) >= grad) {
        distance[side] = d;
        end_pair[side] = here;
        break;
      }
    }
  }
  const int near = distance[0] <= distance[1] ? 0 : 1;
  int blend = 0;
  // the nearer end must turn the edge towards the centre pixel's side for the step to cover it
  if (distance[near] <= kEdgeSearch && ((2 * c - pair < 0) != (end_pair[near] - pair < 0))) {
    blend = 128 - 256 * distance[near] / (distance[0] + distance[1]);
  }
  // sub-pixel term from the 3x3 neighbourhood (weights 2 at the sides, 1 at the corners)
  const std::uint8_t* m = luma + i;
  const int average12 = 2 * (m[-width] + m[width] + m[-1] + m[1]) + m[-width - 1] + m[-width + 1] +
                        m[width - 1] + m[width + 1];
  const int sub = std::min(256, std::abs(average12 - 12 * c) * 256 / (12 * range));
  const int smooth = (768 - 2 * sub) * sub / 256 * sub / 256;  // smoothstep, 1/256
  return std::max(blend, smooth * smooth / 256 * 3 / 4);
}

// Drops the alpha bytes of `rgba` (width * height pixels) into `rgb`, smoothing edges where
// `smooth` (the single-sample picture's stand-in for multisampling): at each pixel whose
// 4-neighbourhood spans a luma range of at least kEdgeMinContrast, the edge's orientation is
// taken from the larger second difference of luma, and the pixel is blended towards its
// neighbour across the edge by EdgeBlend(). Integer arithmetic only, reading the unsmoothed
// picture: the bytes depend on the input alone. Border pixels are copied.
// (The byte arrays are declared not to overlap, __restrict, so that the compiler vectorises
// the per-pixel loops: uint8_t pointers may otherwise alias anything.)
void ResolveRgb(const std::uint8_t* __restrict rgba, int width, int height, bool smooth,
                std::vector<std::uint8_t>* luma_scratch, std::uint8_t* __restrict rgb) {
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  for (std::size_t i = 0; i < pixels; ++i) {
    rgb[3 * i] = rgba[4 * i];
    rgb[3 * i + 1] = rgba[4 * i + 1];
    rgb[3 * i + 2] = rgba[4 * i + 2];
  }
  if (!smooth || width < 3 || height < 3) return;
  // the luma image, then one row of 4-neighbourhood ranges (branch-free: vectorised), which
  // picks the few edge pixels the blend below visits
  luma_scratch->resize(pixels + width);
  std::uint8_t* __restrict luma_out = luma_scratch->data();
  for (std::size_t i = 0; i < pixels; ++i) {
    luma_out[i] = static_cast<std::uint8_t>(
        (77 * rgba[4 * i] + 150 * rgba[4 * i + 1] + 29 * rgba[4 * i + 2]) >> 8);
  }
  const std::vector<std::uint8_t>& luma = *luma_scratch;
  std::uint8_t* ranges = luma_scratch->data() + pixels;
  for (int y = 1; y + 1 < height; ++y) {
    const std::uint8_t* row = luma.data() + static_cast<std::size_t>(y) * width;
    const std::uint8_t* up = row - width;
    const std::uint8_t* down = row + width;
    for (int x = 1; x + 1 < width; ++x) {
      const std::uint8_t hi =
          std::max(std::max(std::max(row[x], up[x]), std::max(down[x], row[x - 1])), row[x + 1]);
      const std::uint8_t lo =
          std::min(std::min(std::min(row[x], up[x]), std::min(down[x], row[x - 1])), row[x + 1]);
      ranges[x] = static_cast<std::uint8_t>(hi - lo);
    }
    for (int x = 1; x + 1 < width; ++x) {
      const int range = ranges[x];
      if (range < kEdgeMinContrast) continue;
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const int c = row[x], n = up[x], s = down[x], w = row[x - 1], e = row[x + 1];
      // an edge along x (rows differ) blends with the row above or below, else a column
      const bool along_x = std::abs(n + s - 2 * c) >= std::abs(w + e - 2 * c);
      const int a = along_x ? n : w, b = along_x ? s : e;
      const std::ptrdiff_t step = along_x ? width : 1;
      const std::ptrdiff_t across = std::abs(a - c) >= std::abs(b - c) ? -step : step;
      const int blend =
          EdgeBlend(luma.data(), width, height, x, y, along_x, static_cast<int>(across), range);
      if (blend <= 0) continue;
      const std::uint8_t* m = rgba + 4 * i;
      const std::uint8_t* o = rgba + 4 * (i + across);
      for (int k = 0; k < 3; ++k) {
        rgb[3 * i + k] =
            static_cast<std::uint8_t>((m[k] * (256 - blend) + o[k] * blend + 128) >> 8);
      }
    }
  }
}

}  // namespace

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
  const Gl::Shaded* program = nullptr;
  ForEachObjectByKind(
      [&](int kind) {
        program = &g.ShadedFor(kind);
        gl.UseProgram(program->program);
        gl.UniformMatrix4fv(program->u_shadow_matrix, 1, GL_FALSE, shadow_matrix.data());
      },
      [&](std::size_t i) { draw_shaded(*program, objects_[i]); });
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

// Resolves the multisampled target (if it is) and reads it back (row 0 = top image row, see
// Camera).
void Renderer::ReadBackRgb(std::vector<std::uint8_t>* rgb) {
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  if (options_.msaa_samples > 1) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, g.msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
    gl.BlitFramebuffer(0, 0, g.width, g.height, 0, 0, g.width, g.height, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
  }  // single-sampled: read the target itself
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  // RGBA matches the buffer's format (a plain copy in Mesa, where GL_RGB takes a generic
  // conversion path); the alpha bytes are dropped here
  const std::size_t pixels = static_cast<std::size_t>(g.width) * g.height;
  rgba_.resize(pixels * 4);
  gl.ReadPixels(0, 0, g.width, g.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  rgb->resize(pixels * 3);
  ResolveRgb(rgba_.data(), g.width, g.height, options_.msaa_samples == 1 && options_.smooth_edges,
             &luma_, rgb->data());
  CheckGlError(gl, "Renderer::RenderRgb()");
}

}  // namespace ft::render
