#pragma once
// Rasterises one scene, frame by frame, with OpenGL 3.3 on an OsmesaContext.
//
// Two kinds of pass per frame:
// - RenderRgb(): the picture, into a single-sample framebuffer (or an MSAA one, see
//   RenderOptions::msaa_samples), read back as sRGB bytes with its edges smoothed. Lambert +
//   Blinn-Phong per light, hemisphere ambient, and an environment reflection that makes metal look
//   shiny and rubber matte. The CLEVR rig: the sun is directional and casts the shadows, key, fill
//   and back are unshadowed point lights. Shadows on objects come from a shadow map (orthographic,
//   fitted to the objects every frame, bilinear PCF); shadows on the floor are the objects
//   projected onto it along the sun's rays (exact, smoothed with the silhouettes, and far cheaper
//   on llvmpipe than a shadow-map lookup on every floor pixel). Floor #808080 (matte), background
//   uniform grey.
// - RenderLabels(): no anti-aliasing, no shading. Per pixel the instance id (0 = floor or
//   background, i = scene.objects[i - 1]: the masks) and, when asked for, the linear depth
//   (camera z in metres of the surface at the pixel centre; 0 where nothing is drawn: the
//   depth and flow outputs start from it).
//
// Surfaces: cubes and mesh shapes are drawn as their triangle meshes (render/mesh.h). Spheres
// and cylinders are drawn in both passes as the exact shapes the physics simulates: ray-cast
// impostors (shaders.h), a proxy mesh that contains the shape generating the fragments, each
// fragment intersecting its ray with the analytic shape, discarding a miss and writing the
// hit's depth and normal; in the multisampled pass one ray per sample sets the coverage, so
// their silhouettes are antialiased like the meshes' edges. The label pass and render/ray_cast.h
// therefore agree on every pixel centre up to the GPU's float rounding. The shadow map and the
// floor shadows use the inscribed tessellations.
//
// Meshes (render/mesh.h) are uploaded once, when the Renderer is built; BeginScene() sets up
// the camera, lights and materials; per frame only the object transforms change.
//
// Implementation: renderer.cc (GL set-up, render targets, scenes), renderer_geometry.cc (mesh
// and floor-grid buffers), renderer_shadow.cc (shadow map), renderer_rgb.cc (shaded pass,
// resolve, readback), renderer_labels.cc (label pass); the GL objects are in renderer_gl.h.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/mesh.h"
#include "render/osmesa_context.h"
#include "render/pose.h"
#include "scenes/scene_spec.h"

namespace ft::render {

struct RenderOptions {
  // Shaded pass. 1 (no multisampling) with smooth_edges: edges are smoothed on the CPU after
  // readback (a 2:1:1 blend across high-contrast edges), at a small part of the cost of 4x
  // MSAA on llvmpipe, which shades every sample's depth and colour.
  int msaa_samples = 1;
  bool smooth_edges = true;   // with msaa_samples = 1 only
  int shadow_map_size = 256;  // px per side (fitted to the objects each frame); 0: no shadows
  // Spacing (px) of the image-space grid the sunlit floor is lit at per vertex (shaders.h,
  // kFloorLitVertexHead); 0 shades it per pixel. Views that reach the horizon always use
  // per-pixel shading.
  int floor_grid_pixels = 32;
  Eigen::Vector3d background_srgb = Eigen::Vector3d::Constant(128.0 / 255.0);
};

class Renderer {
 public:
  // Builds the GL programs and uploads `meshes` into `context` (which must be current on the
  // calling thread, now and for every later call). Keeps references to both; they must
  // outlive the Renderer. Throws ft::InputError on bad options (e.g. more MSAA samples than
  // the context supports) and ft::Error if shaders or framebuffers fail.
  Renderer(OsmesaContext& context, const MeshLibrary& meshes, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Prepares to draw `scene` (camera, lights, object materials; framebuffers sized to the
  // camera). Throws ft::InputError on an invalid camera or more than 255 objects.
  void BeginScene(const scenes::SceneSpec& scene);

  // The shaded picture of the scene with its objects at `poses` (one per object):
  // height * width * 3 bytes, sRGB, top row first.
  void RenderRgb(const std::vector<Pose>& poses, std::vector<std::uint8_t>* rgb);

  // Instance ids (height * width bytes) and linear depth (height * width floats, m) of the
  // scene with its objects at `poses`. Either output may be null; without `depth` the pass
  // writes no camera-z buffer (the ids are the same bytes either way).
  void RenderLabels(const std::vector<Pose>& poses, std::vector<std::uint8_t>* ids,
                    std::vector<float>* depth);

  // The camera of the current scene. Requires BeginScene().
  const Camera& camera() const;
  const RenderOptions& options() const { return options_; }
  // Triangles drawn per pass for the current scene (floor included).
  int scene_triangles() const { return scene_triangles_; }

 private:
  struct Gl;  // GL object names, uniform locations (no GL types in this header)

  void CheckPoses(const std::vector<Pose>& poses, const char* fn) const;
  void ResizeTargets(int width, int height);
  void UpdateModels(const std::vector<Pose>& poses);
  // Uploads the floor, the primitive meshes and the library's current scene meshes.
  void UploadGeometry();
  // Uploads the current camera's floor grid (floor points under an image-space grid) for the
  // per-vertex lit floor, or leaves it empty when the view is not all floor.
  void UploadFloorGrid(double half_extent);
  // the draws of `scene`: each object's mesh, proxy and material, and the floor quad reaching
  // the far clip distance
  void SetUpDraws(const scenes::SceneSpec& scene);
  // Fits the sun's orthographic box to the objects at `poses`, sets light_view_projection_
  // and draws their depth into the shadow map.
  void RenderShadowMap(const std::vector<Pose>& poses);
  // Resolves the shaded pass's multisampled target into `rgb` (RGB bytes, top row first).
  void ReadBackRgb(std::vector<std::uint8_t>* rgb);

  OsmesaContext& context_;
  const MeshLibrary& meshes_;
  RenderOptions options_;
  std::unique_ptr<Gl> gl_;

  // the current scene
  bool has_scene_ = false;
  std::size_t uploaded_scene_meshes_ = 0;  // scene meshes in the GPU buffers
  std::unique_ptr<Camera> camera_;
  int scene_triangles_ = 0;
  bool shadows_ = false;  // the scene has a sun and shadows are enabled
  struct ObjectDraw {
    int mesh = 0;      // index into the uploaded mesh ranges (shadows)
    int proxy = 0;     // the range the shaded and label passes draw (mesh, or impostor proxy)
    int impostor = 0;  // 0 a mesh, 1 a sphere impostor, 2 a cylinder impostor
    Eigen::Vector3f eye = Eigen::Vector3f::Zero();  // per frame: camera in the unit frame
    double scale = 1.0;
    double bounding_radius = 0.0;  // m, at scale
    Eigen::Vector3f albedo_linear = Eigen::Vector3f::Ones();
    float metallic = 0.0f;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // per frame
    Eigen::Matrix3f normal_matrix = Eigen::Matrix3f::Identity();
  };
  std::vector<ObjectDraw> objects_;
  // The shaded and label passes' draw order, one program per kind (ObjectDraw::impostor):
  // meshes, then spheres, then cylinders. For each kind with objects, bind(kind) once, then
  // draw(i) for each of its objects_[i] in scene order.
  template <typename Bind, typename Draw>
  void ForEachObjectByKind(Bind&& bind, Draw&& draw) const {
    for (int kind = 0; kind < 3; ++kind) {
      bool bound = false;
      for (std::size_t i = 0; i < objects_.size(); ++i) {
        if (objects_[i].impostor != kind) continue;
        if (!bound) bind(kind);
        bound = true;
        draw(i);
      }
    }
  }
  ObjectDraw floor_;
  Eigen::Matrix4f view_projection_ = Eigen::Matrix4f::Identity();
  std::vector<std::uint8_t> rgba_;                                       // readback scratch
  std::vector<std::uint8_t> luma_;                                       // edge smoothing
  Eigen::Matrix3d light_from_world_ = Eigen::Matrix3d::Identity();       // sun's view rotation
  Eigen::Matrix4f light_view_projection_ = Eigen::Matrix4f::Identity();  // per frame
};

}  // namespace ft::render
