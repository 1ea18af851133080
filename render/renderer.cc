#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/gl_objects.h"
#include "render/renderer_gl.h"
#include "render/shaders.h"

namespace ft::render {
namespace {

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
  const char* const where = "render::Renderer::Renderer()";
  g.shadow_program =
      LinkProgram(gl, {shaders::kShadowVertex}, {shaders::kShadowFragment}, "shadow", where);
  g.u_light_mvp = gl.GetUniformLocation(g.shadow_program, "u_light_mvp");
  auto shaded = [&](Gl::Shaded* p, const std::vector<const char*>& vertex,
                    const std::vector<const char*>& fragment, const char* name) {
    p->program = LinkProgram(gl, vertex, fragment, name, where);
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
    p->u_eye = at("u_eye");
  };
  using namespace shaders;
  shaded(&g.object, {kShadedVertex}, {kShadedCommon, kLightRig, kObjectShading, kObjectFragment},
         "object");
  const std::string samples = "#define SAMPLES " + std::to_string(options.msaa_samples) + "\n";
  shaded(&g.sphere, {kImpostorVertex},
         {kShadedCommon, kLightRig, kObjectShading, samples.c_str(), kSphereHit, kImpostorFragment},
         "sphere impostor");
  shaded(
      &g.cylinder, {kImpostorVertex},
      {kShadedCommon, kLightRig, kObjectShading, samples.c_str(), kCylinderHit, kImpostorFragment},
      "cylinder impostor");
  shaded(&g.floor, {kShadedVertex}, {kShadedCommon, kLightRig, kFloorFragment}, "floor");
  shaded(&g.floor_shadow, {kFloorShadowVertex}, {kShadedCommon, kLightRig, kFloorFragment},
         "floor shadow");
  shaded(&g.floor_lit, {kFloorLitVertexHead, kLightRig, kFloorLitVertexMain}, {kFloorLitFragment},
         "floor lit");
  auto label = [&](Gl::Label* p, const std::vector<const char*>& vertex,
                   const std::vector<const char*>& fragment, const char* name) {
    p->program = LinkProgram(gl, vertex, fragment, name, where);
    p->u_mvp = gl.GetUniformLocation(p->program, "u_mvp");
    p->u_id = gl.GetUniformLocation(p->program, "u_id");
    p->u_eye = gl.GetUniformLocation(p->program, "u_eye");
  };
  label(&g.label, {kLabelVertex}, {kLabelFragment}, "label");
  label(&g.label_sphere, {kLabelImpostorVertex},
        {kLabelImpostorHead, kSphereHit, kLabelImpostorFragment}, "sphere label");
  label(&g.label_cylinder, {kLabelImpostorVertex},
        {kLabelImpostorHead, kCylinderHit, kLabelImpostorFragment}, "cylinder label");

  gl.GenVertexArrays(1, &g.floor_vao);
  gl.BindVertexArray(g.floor_vao);
  gl.GenBuffers(1, &g.floor_vbo);
  gl.GenBuffers(1, &g.floor_ibo);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.floor_vbo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.floor_ibo);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  gl.BindVertexArray(g.vao);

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
  for (const Gl::Shaded* p :
       {&g.object, &g.sphere, &g.cylinder, &g.floor, &g.floor_shadow, &g.floor_lit}) {
    gl.DeleteProgram(p->program);
  }
  for (const Gl::Label* p : {&g.label, &g.label_sphere, &g.label_cylinder}) {
    gl.DeleteProgram(p->program);
  }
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

void Renderer::SetUpDraws(const scenes::SceneSpec& scene) {
  // objects: mesh, material; the floor is a quad reaching the far clip distance
  objects_.clear();
  scene_triangles_ = 2;
  for (const auto& o : scene.objects) {
    ObjectDraw d;
    d.mesh = o.shape == scenes::Shape::kMesh ? SceneMeshRange(meshes_.SceneMeshIndex(o))
                                             : ShapeRange(o.shape);
    d.proxy = d.mesh;
    if (o.shape == scenes::Shape::kSphere || o.shape == scenes::Shape::kCylinder) {
      d.proxy = ProxyRange(o.shape);
      d.impostor = o.shape == scenes::Shape::kSphere ? 1 : 2;
    }
    d.scale = o.scale;
    d.bounding_radius = meshes_.Get(o).BoundingRadius() * o.scale;
    for (int c = 0; c < 3; ++c)
      d.albedo_linear[c] = static_cast<float>(SrgbToLinear(o.color_rgb[c]));
    d.metallic = o.material.metallic ? 1.0f : 0.0f;
    objects_.push_back(d);
    scene_triangles_ += meshes_.Get(o).triangle_count();
  }
  floor_ = ObjectDraw();
  floor_.mesh = floor_.proxy = kFloorRange;
  const float half = static_cast<float>(camera_->far_clip());
  floor_.model = Eigen::Matrix4f::Identity();
  floor_.model(0, 0) = half;
  floor_.model(1, 1) = half;
  floor_.model.topRightCorner<2, 1>() = camera_->position().head<2>().cast<float>();
  for (int c = 0; c < 3; ++c) {
    floor_.albedo_linear[c] = static_cast<float>(SrgbToLinear(scene.floor.color_rgb[c]));
  }
  UploadFloorGrid(half);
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

  SetUpDraws(scene);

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
  for (const Gl::Shaded* p :
       {&g.object, &g.sphere, &g.cylinder, &g.floor, &g.floor_shadow, &g.floor_lit}) {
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
    // the camera centre in the unit shape frame, for the impostors' rays (double, then float)
    d.eye = (r.transpose() * (camera_->position() - poses[i].position) / d.scale).cast<float>();
  }
}

}  // namespace ft::render
