#include "render/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/mesh_bvh.h"

namespace ft::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Appends a triangle; a, b, c are counter-clockwise seen from outside.
void AddTriangle(Mesh* m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m->indices.insert(m->indices.end(), {a, b, c});
}

std::uint32_t AddVertex(Mesh* m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m->positions.push_back(p);
  m->normals.push_back(n);
  return static_cast<std::uint32_t>(m->positions.size() - 1);
}

}  // namespace

double Mesh::BoundingRadius() const {
  double r = 0.0;
  for (const auto& p : positions) r = std::max(r, static_cast<double>(p.norm()));
  return r;
}

Mesh MakeCubeMesh() {
  Mesh m;
  // one quad per face, normal along +-axis; (u, v) span the face with u x v = normal
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);
      const Eigen::Vector3f c = 0.5f * n;
      const std::uint32_t base = AddVertex(&m, c - 0.5f * u - 0.5f * v, n);
      AddVertex(&m, c + 0.5f * u - 0.5f * v, n);
      AddVertex(&m, c + 0.5f * u + 0.5f * v, n);
      AddVertex(&m, c - 0.5f * u + 0.5f * v, n);
      AddTriangle(&m, base, base + 1, base + 2);
      AddTriangle(&m, base, base + 2, base + 3);
    }
  }
  return m;
}

Mesh MakeCylinderMesh(int segments) {
  if (segments < 3 || segments > 1024) {
    throw InputError("render::MakeCylinderMesh(): segments must be in 3..1024, got " +
                     std::to_string(segments));
  }
  Mesh m;
  const float r = 0.5f, h = 0.5f;
  auto ring = [&](int i) {
    const double a = 2.0 * kPi * i / segments;
    return Eigen::Vector3f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
  };
  // side: smooth radial normals, two vertices (bottom, top) per segment boundary
  const std::uint32_t side = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector3f d = ring(i);
    AddVertex(&m, r * d - Eigen::Vector3f(0, 0, h), d);
    AddVertex(&m, r * d + Eigen::Vector3f(0, 0, h), d);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t b0 = side + 2 * i, t0 = b0 + 1;
    const std::uint32_t b1 = side + 2 * ((i + 1) % segments), t1 = b1 + 1;
    AddTriangle(&m, b0, b1, t1);
    AddTriangle(&m, b0, t1, t0);
  }
  // caps: flat normals, fans around the first vertex
  for (int sign = -1; sign <= 1; sign += 2) {
    const Eigen::Vector3f n(0, 0, static_cast<float>(sign));
    const std::uint32_t cap = static_cast<std::uint32_t>(m.positions.size());
    for (int i = 0; i < segments; ++i) AddVertex(&m, r * ring(i) + h * n, n);
    for (int i = 1; i + 1 < segments; ++i) {
      if (sign > 0) {
        AddTriangle(&m, cap, cap + i, cap + i + 1);
      } else {
        AddTriangle(&m, cap, cap + i + 1, cap + i);
      }
    }
  }
  return m;
}

Mesh MakeSphereMesh(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 6) {
    throw InputError("render::MakeSphereMesh(): subdivisions must be in 0..6, got " +
                     std::to_string(subdivisions));
  }
  // icosahedron: 12 vertices (0, +-1, +-g) and cyclic permutations, 20 faces
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // subdivide: split each edge at its (renormalised) midpoint, shared between the two faces
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const auto id = static_cast<std::uint32_t>(v.size() - 1);
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]),
                          ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  Mesh m;
  for (const auto& p : v) AddVertex(&m, (0.5 * p).cast<float>(), p.cast<float>());
  for (const auto& f : faces) AddTriangle(&m, f[0], f[1], f[2]);
  return m;
}

Mesh MakeShapeMesh(scenes::Shape shape, const MeshDetail& detail) {
  switch (shape) {
    case scenes::Shape::kCube:
      return MakeCubeMesh();
    case scenes::Shape::kCylinder:
      return MakeCylinderMesh(detail.cylinder_segments);
    case scenes::Shape::kSphere:
      return MakeSphereMesh(detail.sphere_subdivisions);
    default:
      break;
  }
  throw InputError(std::string("render::MakeShapeMesh(): no built-in mesh for shape ") +
                   scenes::ShapeName(shape));
}

Mesh MakeProxyMesh(scenes::Shape shape, const MeshDetail& detail) {
  if (shape != scenes::Shape::kSphere && shape != scenes::Shape::kCylinder) {
    throw InputError(std::string("render::MakeProxyMesh(): no impostor proxy for shape ") +
                     scenes::ShapeName(shape));
  }
  Mesh m = MakeShapeMesh(shape, detail);
  // the sphere: the nearest face plane to the centre must reach radius 0.5; the cylinder: the
  // side's apothem must reach radius 0.5 (its caps already lie on the cap planes)
  double inner = 0.5;
  if (shape == scenes::Shape::kSphere) {
    for (int t = 0; t < m.triangle_count(); ++t) {
      const Eigen::Vector3d a = m.positions[m.indices[3 * t]].cast<double>();
      const Eigen::Vector3d b = m.positions[m.indices[3 * t + 1]].cast<double>();
      const Eigen::Vector3d c = m.positions[m.indices[3 * t + 2]].cast<double>();
      inner = std::min(inner, std::abs((b - a).cross(c - a).normalized().dot(a)));
    }
  } else {
    inner = 0.5 * std::cos(kPi / detail.cylinder_segments);
  }
  constexpr double kMargin = 1e-3;
  const float radial = static_cast<float>(0.5 / inner * (1.0 + kMargin));
  const float axial = static_cast<float>(shape == scenes::Shape::kSphere ? radial : 1.0 + kMargin);
  for (auto& p : m.positions) p = Eigen::Vector3f(radial * p.x(), radial * p.y(), axial * p.z());
  return m;
}

}  // namespace ft::render

namespace ft::render {

// A scene mesh shape as drawn and cast, kept from scene to scene.
struct MeshLibrary::Cached {
  std::shared_ptr<const scenes::MeshShape> shape;  // held, so the address stays its own
  Mesh mesh;
  std::unique_ptr<const MeshBvh> bvh;
  std::uint64_t last_scene = 0;  // the last SetSceneMeshes() call that used it
};

MeshLibrary::MeshLibrary(const MeshDetail& detail) : detail_(detail) {
  for (scenes::Shape shape : scenes::AllShapes()) {
    FT_CHECK(static_cast<int>(shape) == static_cast<int>(meshes_.size()));
    meshes_.push_back(MakeShapeMesh(shape, detail));
    const bool curved = shape == scenes::Shape::kSphere || shape == scenes::Shape::kCylinder;
    proxies_.push_back(curved ? MakeProxyMesh(shape, detail) : Mesh());
  }
  for (const Mesh& m : meshes_) bvhs_.push_back(std::make_unique<const MeshBvh>(m));
}

MeshLibrary::~MeshLibrary() = default;

const Mesh& MeshLibrary::Proxy(scenes::Shape shape) const {
  const auto i = static_cast<std::size_t>(shape);
  if (i >= proxies_.size() || proxies_[i].positions.empty()) {
    throw InputError(std::string("render::MeshLibrary::Proxy(): no impostor proxy for shape ") +
                     scenes::ShapeName(shape));
  }
  return proxies_[i];
}

}  // namespace ft::render

namespace ft::render {

const Mesh& MeshLibrary::Get(scenes::Shape shape) const {
  const auto i = static_cast<std::size_t>(shape);
  if (i >= meshes_.size()) {
    throw InputError(std::string("render::MeshLibrary::Get(): no built-in mesh for shape ") +
                     scenes::ShapeName(shape));
  }
  return meshes_[i];
}

}  // namespace ft::render

namespace ft::render {

Mesh MakeTriangleMesh(const scenes::TriangleMesh& in, double crease_degrees) {
  // face normals (unnormalised: length = 2 * area) and the faces around each vertex
  const std::size_t nt = in.triangles.size();
  std::vector<Eigen::Vector3d> face(nt);
  std::vector<std::vector<std::uint32_t>> around(in.vertices.size());
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = in.triangles[t];
    face[t] = (in.vertices[tri[1]] - in.vertices[tri[0]])
                  .cross(in.vertices[tri[2]] - in.vertices[tri[0]]);
    for (int k = 0; k < 3; ++k) around[tri[k]].push_back(static_cast<std::uint32_t>(t));
  }
  const double cos_crease = std::cos(crease_degrees * M_PI / 180.0);
  Mesh m;
  m.positions.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3d own = face[t].normalized();
    for (int k = 0; k < 3; ++k) {
      const int v = in.triangles[t][k];
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (std::uint32_t f : around[v]) {
        if (face[f].normalized().dot(own) >= cos_crease) n += face[f];
      }
      m.positions.push_back(in.vertices[v].cast<float>());
      m.normals.push_back(n.normalized().cast<float>());
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() - 1));
    }
  }
  return m;
}

const Mesh& MeshLibrary::Get(const scenes::ObjectSpec& object) const {
  if (object.shape != scenes::Shape::kMesh) return Get(object.shape);
  const int i = SceneMeshIndex(object);
  if (i < 0) {
    throw InputError("render::MeshLibrary::Get(): mesh shape '" +
                     (object.mesh ? object.mesh->name : std::string("?")) +
                     "' is not registered (call SetSceneMeshes() first)");
  }
  return scene_[static_cast<std::size_t>(i)]->mesh;
}

const MeshBvh& MeshLibrary::Bvh(const scenes::ObjectSpec& object) const {
  if (object.shape != scenes::Shape::kMesh) {
    Get(object.shape);  // throws for a shape without a mesh
    return *bvhs_[static_cast<std::size_t>(object.shape)];
  }
  Get(object);  // throws for an unregistered mesh shape
  return *scene_[static_cast<std::size_t>(SceneMeshIndex(object))]->bvh;
}

void MeshLibrary::SetSceneMeshes(const scenes::SceneSpec& scene) {
  ++scenes_seen_;
  scene_.clear();
  scene_meshes_.clear();
  for (const auto& o : scene.objects) {
    if (o.shape != scenes::Shape::kMesh || SceneMeshIndex(o) >= 0) continue;
    if (o.mesh == nullptr)
      throw InputError("render::MeshLibrary::SetSceneMeshes(): a mesh object has no mesh");
    auto it = std::find_if(cache_.begin(), cache_.end(),
                           [&](const auto& c) { return c->shape.get() == o.mesh.get(); });
    if (it == cache_.end()) {
      auto c = std::make_unique<Cached>();
      c->shape = o.mesh;
      c->mesh = MakeTriangleMesh(o.mesh->mesh);
      c->bvh = std::make_unique<const MeshBvh>(c->mesh);
      cache_.push_back(std::move(c));
      it = cache_.end() - 1;
    }
    (*it)->last_scene = scenes_seen_;
    scene_.push_back(it->get());
    scene_meshes_.push_back(&(*it)->mesh);
  }
  // past the budget, drop the least recently used of those this scene does not use
  std::size_t triangles = 0;
  for (const auto& c : cache_) triangles += static_cast<std::size_t>(c->mesh.triangle_count());
  while (triangles > kCachedTriangles) {
    auto oldest = cache_.end();
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if ((*it)->last_scene == scenes_seen_) continue;
      if (oldest == cache_.end() || (*it)->last_scene < (*oldest)->last_scene) oldest = it;
    }
    if (oldest == cache_.end()) break;
    triangles -= static_cast<std::size_t>((*oldest)->mesh.triangle_count());
    cache_.erase(oldest);
  }
}

int MeshLibrary::SceneMeshIndex(const scenes::ObjectSpec& object) const {
  if (object.shape != scenes::Shape::kMesh) return -1;
  for (std::size_t i = 0; i < scene_.size(); ++i) {
    if (scene_[i]->shape.get() == object.mesh.get()) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace ft::render
