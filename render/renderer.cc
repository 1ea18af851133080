#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/gl_api.h"
#include "render/shaders.h"

namespace ft::render {
namespace {

constexpr int kFloorRange = 0;  // mesh range 0 is the floor quad, 1 + int(shape) the shapes

// Linear-light weights of the raster approximation of the CLEVR rig (tuned by eye against the
// look of Kubric's MOVi-A frames): the sun is a directional light, the area lights (key, fill,
// back) are point lights; their Blender intensities (sun 0.45, key 100, fill 30, back 50)
// scale these factors.
constexpr double kSunWeight = 1.9;      // per unit of sun strength
constexpr double kAreaWeight = 0.0055;  // per unit of area-light power
const Eigen::Vector3f kSkyAmbient(0.20f, 0.20f, 0.21f);
const Eigen::Vector3f kGroundAmbient(0.10f, 0.10f, 0.10f);

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

GLuint CompileShader(const GlApi& gl, GLenum type, const std::vector<const char*>& sources,
                     const char* name) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
    gl.DeleteShader(shader);
    throw Error(std::string("render::Renderer::Renderer(): cannot compile ") + name +
                " shader: " + log);
  }
  return shader;
}

GLuint LinkProgram(const GlApi& gl, const std::vector<const char*>& vertex,
                   const std::vector<const char*>& fragment, const char* name) {
  const GLuint vs = CompileShader(gl, GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = CompileShader(gl, GL_FRAGMENT_SHADER, fragment, name);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(program, sizeof(log) - 1, nullptr, log);
    gl.DeleteProgram(program);
    throw Error(std::string("render::Renderer::Renderer(): cannot link ") + name +
                " program: " + log);
  }
  return program;
}

void CheckFramebuffer(const GlApi& gl, const char* name) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(std::string("render::Renderer: ") + name + " framebuffer incomplete (0x" +
                std::to_string(status) + ")");
  }
}

// World-from-light rotation for a light looking along `forward` (columns x, y, z as in the
// camera convention: x right, y down, z forward).
Eigen::Matrix3d LookRotation(const Eigen::Vector3d& forward) {
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(z.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = z.cross(up).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

}  // namespace

struct Renderer::Gl {
  const GlApi* api = nullptr;

  // geometry: one interleaved (position, normal) buffer holding the floor and every shape
  GLuint vao = 0, vbo = 0, ibo = 0;
  struct Range {
    GLint base_vertex = 0;
    GLsizei index_count = 0;
    std::size_t index_offset = 0;  // bytes
  };
  std::vector<Range> ranges;

  // programs and their uniforms
  GLuint shadow_program = 0, label_program = 0;
  GLint u_light_mvp = -1;
  GLint u_mvp = -1, u_id = -1;
  struct Shaded {  // the object and the floor program share their uniforms
    GLuint program = 0;
    GLint u_model = -1, u_normal_matrix = -1, u_view_projection = -1, u_shadow_matrix = -1,
          u_sun_direction = -1, u_sun_color = -1, u_point_position = -1, u_point_color = -1,
          u_sky = -1, u_ground = -1, u_camera = -1, u_albedo = -1, u_shadow_enabled = -1,
          u_shadow_map = -1, u_metallic = -1, u_sunlit = -1;
  };
  Shaded object, floor, floor_shadow, floor_lit;

  // the current scene's floor grid (world positions of image-space grid points)
  GLuint floor_vao = 0, floor_vbo = 0, floor_ibo = 0;
  GLsizei floor_index_count = 0;

  // render targets
  GLuint shadow_fbo = 0, shadow_texture = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0;
  GLuint label_fbo = 0, label_id = 0, label_depth = 0, label_zbuffer = 0;
  int width = 0, height = 0;

  void Draw(int range) const {
    const Range& r = ranges[range];
    api->DrawElementsBaseVertex(GL_TRIANGLES, r.index_count, GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(r.index_offset), r.base_vertex);
  }
};

Renderer::Renderer(OsmesaContext& context, const MeshLibrary& meshes, const RenderOptions& options)
    : context_(context), meshes_(meshes), options_(options), gl_(std::make_unique<Gl>()) {
  const std::string fn = "render::Renderer::Renderer(): ";
  if (options.msaa_samples < 1 || options.msaa_samples > context.max_samples()) {
    throw InputError(fn + "msaa_samples must be in 1.." + std::to_string(context.max_samples()) +
                     ", got " + std::to_string(options.msaa_samples));
  }
  if (options.floor_grid_pixels < 0 || options.floor_grid_pixels > kMaxResolution) {
    throw InputError(fn + "floor_grid_pixels must be in 0.." + std::to_string(kMaxResolution) +
                     ", got " + std::to_string(options.floor_grid_pixels));
  }
  if (options.shadow_map_size < 0 || options.shadow_map_size > 8192) {
    throw InputError(fn + "shadow_map_size must be in 0..8192, got " +
                     std::to_string(options.shadow_map_size));
  }
  const GlApi& gl = context.gl();
  Gl& g = *gl_;
  g.api = &gl;

  gl.GenVertexArrays(1, &g.vao);
  gl.BindVertexArray(g.vao);
  gl.GenBuffers(1, &g.vbo);
  gl.GenBuffers(1, &g.ibo);
  UploadGeometry();

  // programs
  g.shadow_program =
      LinkProgram(gl, {shaders::kShadowVertex}, {shaders::kShadowFragment}, "shadow");
  g.u_light_mvp = gl.GetUniformLocation(g.shadow_program, "u_light_mvp");
  auto shaded = [&](Gl::Shaded* p, const std::vector<const char*>& vertex,
                    const std::vector<const char*>& fragment, const char* name) {
    p->program = LinkProgram(gl, vertex, fragment, name);
    auto at = [&](const char* u) { return gl.GetUniformLocation(p->program, u); };
    p->u_model = at("u_model");
    p->u_normal_matrix = at("u_normal_matrix");
    p->u_view_projection = at("u_view_projection");
    p->u_shadow_matrix = at("u_shadow_matrix");
    p->u_sun_direction = at("u_sun_direction");
    p->u_sun_color = at("u_sun_color");
    p->u_point_position = at("u_point_position");
    p->u_point_color = at("u_point_color");
    p->u_sky = at("u_sky");
    p->u_ground = at("u_ground");
    p->u_camera = at("u_camera");
    p->u_albedo = at("u_albedo");
    p->u_shadow_enabled = at("u_shadow_enabled");
    p->u_shadow_map = at("u_shadow_map");
    p->u_metallic = at("u_metallic");
    p->u_sunlit = at("u_sunlit");
  };
  using namespace shaders;
  shaded(&g.object, {kShadedVertex}, {kShadedCommon, kLightRig, kObjectFragment}, "object");
  shaded(&g.floor, {kShadedVertex}, {kShadedCommon, kLightRig, kFloorFragment}, "floor");
  shaded(&g.floor_shadow, {kFloorShadowVertex}, {kShadedCommon, kLightRig, kFloorFragment},
         "floor shadow");
  shaded(&g.floor_lit, {kFloorLitVertexHead, kLightRig, kFloorLitVertexMain},
         {kFloorLitFragment}, "floor lit");
  g.label_program = LinkProgram(gl, {kLabelVertex}, {kLabelFragment}, "label");

  gl.GenVertexArrays(1, &g.floor_vao);
  gl.BindVertexArray(g.floor_vao);
  gl.GenBuffers(1, &g.floor_vbo);
  gl.GenBuffers(1, &g.floor_ibo);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.floor_vbo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.floor_ibo);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  gl.BindVertexArray(g.vao);
  g.u_mvp = gl.GetUniformLocation(g.label_program, "u_mvp");
  g.u_id = gl.GetUniformLocation(g.label_program, "u_id");

  // shadow map: a depth texture compared in the shader (hardware PCF), lit outside
  const int s = std::max(options.shadow_map_size, 1);
  gl.GenTextures(1, &g.shadow_texture);
  gl.BindTexture(GL_TEXTURE_2D, g.shadow_texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, s, s, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl.GenFramebuffers(1, &g.shadow_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.shadow_fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.shadow_texture, 0);
  gl.DrawBuffer(GL_NONE);
  gl.ReadBuffer(GL_NONE);
  CheckFramebuffer(gl, "shadow");

  // fixed state: depth test, back-face culling (front faces wind clockwise in window
  // coordinates, see Camera::ProjectionMatrix), tight pixel packing
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.FrontFace(GL_CW);
  gl.CullFace(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  CheckGlError(gl, "Renderer::Renderer()");
}

Renderer::~Renderer() {
  const GlApi& gl = context_.gl();
  Gl& g = *gl_;
  const GLuint fbos[] = {g.shadow_fbo, g.msaa_fbo, g.resolve_fbo, g.label_fbo};
  gl.DeleteFramebuffers(4, fbos);
  const GLuint rbs[] = {g.msaa_color, g.msaa_depth,  g.resolve_color,
                        g.label_id,   g.label_depth, g.label_zbuffer};
  gl.DeleteRenderbuffers(6, rbs);
  gl.DeleteTextures(1, &g.shadow_texture);
  gl.DeleteProgram(g.shadow_program);
  gl.DeleteProgram(g.object.program);
  gl.DeleteProgram(g.floor.program);
  gl.DeleteProgram(g.floor_shadow.program);
  gl.DeleteProgram(g.floor_lit.program);
  gl.DeleteProgram(g.label_program);
  const GLuint buffers[] = {g.vbo, g.ibo, g.floor_vbo, g.floor_ibo};
  gl.DeleteBuffers(4, buffers);
  const GLuint arrays[] = {g.vao, g.floor_vao};
  gl.DeleteVertexArrays(2, arrays);
}

void Renderer::ResizeTargets(int width, int height) {
  Gl& g = *gl_;
  if (g.width == width && g.height == height) return;
  const GlApi& gl = *g.api;
  auto renderbuffer = [&](GLuint* rb, int samples, GLenum format) {
    if (*rb == 0) gl.GenRenderbuffers(1, rb);
    gl.BindRenderbuffer(GL_RENDERBUFFER, *rb);
    if (samples > 1) {
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    } else {
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    }
  };
  const int samples = options_.msaa_samples;

  // shaded pass: multisampled colour + depth, resolved into a single-sample colour buffer
  if (g.msaa_fbo == 0) gl.GenFramebuffers(1, &g.msaa_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.msaa_fbo);
  renderbuffer(&g.msaa_color, samples, GL_RGBA8);
  renderbuffer(&g.msaa_depth, samples, GL_DEPTH_COMPONENT32F);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.msaa_color);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.msaa_depth);
  CheckFramebuffer(gl, "shaded");
  if (g.resolve_fbo == 0) gl.GenFramebuffers(1, &g.resolve_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
  renderbuffer(&g.resolve_color, 1, GL_RGBA8);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                             g.resolve_color);
  CheckFramebuffer(gl, "resolve");

  // label pass: uint8 ids + float linear depth + a float depth buffer, single-sample
  if (g.label_fbo == 0) gl.GenFramebuffers(1, &g.label_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.label_fbo);
  renderbuffer(&g.label_id, 1, GL_R8UI);
  renderbuffer(&g.label_depth, 1, GL_R32F);
  renderbuffer(&g.label_zbuffer, 1, GL_DEPTH_COMPONENT32F);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.label_id);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, g.label_depth);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.label_zbuffer);
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, draw_buffers);
  CheckFramebuffer(gl, "label");
  CheckGlError(gl, "Renderer::BeginScene()");
  g.width = width;
  g.height = height;
}

void Renderer::UploadGeometry() {
  // geometry: floor quad (CCW seen from +z), the primitive shapes in enum order, then the
  // current scene's mesh shapes
  const GlApi& gl = *gl_->api;
  Gl& g = *gl_;
  g.ranges.clear();
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  auto append = [&](const Mesh& m) {
    Gl::Range r;
    r.base_vertex = static_cast<GLint>(vertices.size() / 6);
    r.index_offset = indices.size() * sizeof(std::uint32_t);
    r.index_count = static_cast<GLsizei>(m.indices.size());
    for (int v = 0; v < m.vertex_count(); ++v) {
      vertices.insert(vertices.end(), {m.positions[v].x(), m.positions[v].y(), m.positions[v].z(),
                                       m.normals[v].x(), m.normals[v].y(), m.normals[v].z()});
    }
    indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    g.ranges.push_back(r);
  };
  Mesh floor;
  floor.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  floor.normals.assign(4, Eigen::Vector3f::UnitZ());
  floor.indices = {0, 1, 2, 0, 2, 3};
  append(floor);
  for (scenes::Shape shape : scenes::AllShapes()) append(meshes_.Get(shape));
  for (const Mesh& m : meshes_.scene_meshes()) append(m);
  uploaded_scene_meshes_ = meshes_.scene_meshes().size();

  gl.BindVertexArray(g.vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
  gl.BufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(),
                GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                         reinterpret_cast<const void*>(3 * sizeof(float)));
  CheckGlError(gl, "Renderer::UploadGeometry()");
}

void Renderer::UploadFloorGrid(double half_extent) {
  // the floor point seen through every grid point of the image (corners included); when one
  // of them sees no floor inside the drawn quad and the clip range (a view reaching the
  // horizon), the floor is shaded per pixel instead
  Gl& g = *gl_;
  const GlApi& gl = *g.api;
  const Camera& cam = *camera_;
  g.floor_index_count = 0;
  if (options_.floor_grid_pixels == 0) return;
  const int nx = std::clamp(cam.width() / options_.floor_grid_pixels, 1, kMaxResolution);
  const int ny = std::clamp(cam.height() / options_.floor_grid_pixels, 1, kMaxResolution);
  std::vector<float> vertices;
  vertices.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1) * 3);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const Eigen::Vector2d pixel(cam.width() * static_cast<double>(i) / nx,
                                  cam.height() * static_cast<double>(j) / ny);
      const Ray ray = cam.RayThrough(pixel);
      if (!(ray.direction.z() < 0.0)) return;
      const Eigen::Vector3d p = ray.origin - (ray.origin.z() / ray.direction.z()) * ray.direction;
      const double depth = cam.WorldToCamera(p).z();
      const Eigen::Vector2d from_centre = p.head<2>() - cam.position().head<2>();
      if (!(depth > cam.near_clip() && depth < cam.far_clip()) ||
          from_centre.cwiseAbs().maxCoeff() > half_extent) {
        return;
      }
      vertices.insert(vertices.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f});
    }
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<std::size_t>(nx) * ny * 6);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = j * (nx + 1) + i, b = a + 1, c = a + (nx + 1), d = c + 1;
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  }
  gl.BindVertexArray(g.floor_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.floor_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(),
                GL_STATIC_DRAW);
  gl.BindVertexArray(g.vao);
  g.floor_index_count = static_cast<GLsizei>(indices.size());
}

void Renderer::BeginScene(const scenes::SceneSpec& scene) {
  const std::string fn = "render::Renderer::BeginScene(): ";
  if (scene.objects.size() > 255) {
    throw InputError(fn + std::to_string(scene.objects.size()) +
                     " objects; instance ids are 8-bit, at most 255 objects are supported");
  }
  // re-upload when this scene's mesh shapes differ from the buffers' (primitives never change)
  if (uploaded_scene_meshes_ != 0 || !meshes_.scene_meshes().empty()) UploadGeometry();
  has_scene_ = false;
  camera_ = std::make_unique<Camera>(scene.camera);
  ResizeTargets(camera_->width(), camera_->height());
  view_projection_ = (camera_->ProjectionMatrix() * camera_->ViewMatrix()).cast<float>();

  // objects: mesh, material; the floor is a quad reaching the far clip distance
  objects_.clear();
  scene_triangles_ = 2;
  for (const auto& o : scene.objects) {
    ObjectDraw d;
    d.mesh = o.shape == scenes::Shape::kMesh
                 ? 1 + static_cast<int>(scenes::AllShapes().size()) + meshes_.SceneMeshIndex(o)
                 : 1 + static_cast<int>(o.shape);
    d.scale = o.scale;
    d.bounding_radius = meshes_.Get(o).BoundingRadius() * o.scale;
    for (int c = 0; c < 3; ++c)
      d.albedo_linear[c] = static_cast<float>(SrgbToLinear(o.color_rgb[c]));
    d.metallic = o.material.metallic ? 1.0f : 0.0f;
    objects_.push_back(d);
    scene_triangles_ += meshes_.Get(o).triangle_count();
  }
  floor_ = ObjectDraw();
  floor_.mesh = kFloorRange;
  const float half = static_cast<float>(camera_->far_clip());
  floor_.model = Eigen::Matrix4f::Identity();
  floor_.model(0, 0) = half;
  floor_.model(1, 1) = half;
  floor_.model.topRightCorner<2, 1>() = camera_->position().head<2>().cast<float>();
  for (int c = 0; c < 3; ++c) {
    floor_.albedo_linear[c] = static_cast<float>(SrgbToLinear(scene.floor.color_rgb[c]));
  }
  UploadFloorGrid(half);

  // lights: the sun is directional (and casts the mapped shadow), up to three others are
  // point lights
  Eigen::Vector3f sun_color = Eigen::Vector3f::Zero();
  Eigen::Vector3d sun_direction = Eigen::Vector3d::UnitZ();
  float point_positions[9] = {0}, point_colors[9] = {0};
  int points = 0;
  bool have_sun = false;
  for (const auto& light : scene.lights) {
    if (light.name == "sun" && !have_sun) {
      have_sun = true;
      sun_direction = light.position.normalized();
      sun_color = (kSunWeight * light.intensity * light.color_rgb).cast<float>();
    } else if (points < 3) {
      for (int c = 0; c < 3; ++c) {
        point_positions[3 * points + c] = static_cast<float>(light.position[c]);
        point_colors[3 * points + c] =
            static_cast<float>(kAreaWeight * light.intensity * light.color_rgb[c]);
      }
      ++points;
    }
  }
  shadows_ = have_sun && sun_direction.z() > 0.05 && options_.shadow_map_size > 0;

  // the shadow camera looks along -sun_direction; its box is fitted to the casters per frame
  light_from_world_ = LookRotation(-sun_direction).transpose();

  // per-scene uniforms of both shaded programs
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  const Eigen::Vector3f cam = camera_->position().cast<float>();
  const Eigen::Vector3f sun_dir = sun_direction.cast<float>();
  for (const Gl::Shaded* p : {&g.object, &g.floor, &g.floor_shadow, &g.floor_lit}) {
    gl.UseProgram(p->program);
    gl.UniformMatrix4fv(p->u_view_projection, 1, GL_FALSE, view_projection_.data());
    gl.Uniform3fv(p->u_sun_direction, 1, sun_dir.data());
    gl.Uniform3fv(p->u_sun_color, 1, sun_color.data());
    gl.Uniform3fv(p->u_point_position, 3, point_positions);
    gl.Uniform3fv(p->u_point_color, 3, point_colors);
    gl.Uniform3fv(p->u_sky, 1, kSkyAmbient.data());
    gl.Uniform3fv(p->u_ground, 1, kGroundAmbient.data());
    gl.Uniform3fv(p->u_camera, 1, cam.data());
    gl.Uniform1f(p->u_shadow_enabled, shadows_ && !objects_.empty() ? 1.0f : 0.0f);
    gl.Uniform1i(p->u_shadow_map, 0);
    gl.Uniform1f(p->u_sunlit, p == &g.floor_shadow ? 0.0f : 1.0f);
    gl.Uniform3fv(p->u_albedo, 1, floor_.albedo_linear.data());
  }
  CheckGlError(gl, "Renderer::BeginScene()");
  has_scene_ = true;
}

const Camera& Renderer::camera() const {
  FT_CHECK_MSG(has_scene_, "Renderer::camera() before BeginScene()");
  return *camera_;
}

void Renderer::CheckPoses(const std::vector<Pose>& poses, const char* fn) const {
  if (!has_scene_)
    throw InputError(std::string("render::Renderer::") + fn +
                     ": no scene (call BeginScene() first)");
  if (poses.size() != objects_.size()) {
    throw InputError(std::string("render::Renderer::") + fn + ": " + std::to_string(poses.size()) +
                     " poses for " + std::to_string(objects_.size()) + " objects");
  }
}

void Renderer::UpdateModels(const std::vector<Pose>& poses) {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    ObjectDraw& d = objects_[i];
    const Eigen::Matrix3d r = poses[i].rotation.toRotationMatrix();
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = r * d.scale;
    m.topRightCorner<3, 1>() = poses[i].position;
    d.model = m.cast<float>();
    d.normal_matrix = r.cast<float>();
  }
}

void Renderer::RenderRgb(const std::vector<Pose>& poses, std::vector<std::uint8_t>* rgb) {
  CheckPoses(poses, "RenderRgb()");
  FT_CHECK(rgb != nullptr);
  UpdateModels(poses);
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  gl.BindVertexArray(g.vao);

  // shadow pass: objects only (nothing lies below the floor), no culling, slope-scaled offset;
  // the orthographic box is fitted to the casters' bounding spheres, so the map's resolution
  // goes where shadows are (receivers outside the box have no caster above them: lit)
  if (shadows_ && !objects_.empty()) {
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
    g.Draw(d.mesh);
  };
  Eigen::Matrix4f shadow_matrix = Eigen::Matrix4f::Identity();
  shadow_matrix.topLeftCorner<3, 3>() *= 0.5f;
  shadow_matrix.topRightCorner<3, 1>().setConstant(0.5f);
  shadow_matrix = shadow_matrix * light_view_projection_;  // world -> [0, 1]^3 of the map
  gl.UseProgram(g.object.program);
  gl.UniformMatrix4fv(g.object.u_shadow_matrix, 1, GL_FALSE, shadow_matrix.data());
  for (const ObjectDraw& d : objects_) draw_shaded(g.object, d);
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

  // resolve and read back (row 0 = top image row, see Camera)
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

void Renderer::RenderLabels(const std::vector<Pose>& poses, std::vector<std::uint8_t>* ids,
                            std::vector<float>* depth) {
  CheckPoses(poses, "RenderLabels()");
  UpdateModels(poses);
  const GlApi& gl = context_.gl();
  const Gl& g = *gl_;
  gl.BindVertexArray(g.vao);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.label_fbo);
  gl.Viewport(0, 0, g.width, g.height);
  const GLuint zero_id[4] = {0, 0, 0, 0};
  const float zero_depth[4] = {0, 0, 0, 0};
  const float one = 1.0f;
  gl.ClearBufferuiv(GL_COLOR, 0, zero_id);
  gl.ClearBufferfv(GL_COLOR, 1, zero_depth);
  gl.ClearBufferfv(GL_DEPTH, 0, &one);
  gl.Enable(GL_CULL_FACE);
  gl.UseProgram(g.label_program);
  auto draw = [&](const ObjectDraw& d, unsigned id) {
    const Eigen::Matrix4f mvp = view_projection_ * d.model;
    gl.UniformMatrix4fv(g.u_mvp, 1, GL_FALSE, mvp.data());
    gl.Uniform1ui(g.u_id, id);
    g.Draw(d.mesh);
  };
  for (std::size_t i = 0; i < objects_.size(); ++i) draw(objects_[i], static_cast<unsigned>(i + 1));
  draw(floor_, 0);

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
