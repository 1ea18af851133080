// The Renderer's geometry buffers: the meshes it draws and the current camera's floor grid.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/renderer_gl.h"

namespace ft::render {

void Renderer::UploadGeometry() {
  // geometry: floor quad (CCW seen from +z), the primitive shapes in enum order, the impostor
  // proxies, then the current scene's mesh shapes (ranges: renderer_gl.h)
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
  // the impostor proxies, in the order of ProxyRange()
  append(meshes_.Proxy(scenes::Shape::kCylinder));
  append(meshes_.Proxy(scenes::Shape::kSphere));
  for (const Mesh* m : meshes_.scene_meshes()) append(*m);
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

}  // namespace ft::render
