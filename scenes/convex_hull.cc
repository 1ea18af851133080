#include "scenes/convex_hull.h"

#include <cstdio>
#include <map>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/error.h"

namespace ft::scenes {

TriangleMesh ConvexHull(const TriangleMesh& mesh, const std::string& where) {
  if (mesh.vertices.size() < 4) throw InputError(where + ": a convex hull needs at least 4 points");
  std::vector<coordT> points;
  points.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) points.insert(points.end(), {v.x(), v.y(), v.z()});

  // "Qt": triangulated output; "Qs": search all points for the initial simplex (robust on
  // symmetric inputs). Qhull's messages go to /dev/null; failures are reported by exit code.
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, stderr);
  std::FILE* sink = std::fopen("/dev/null", "w");
  char options[] = "qhull Qt Qs";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(mesh.vertices.size()), points.data(), False,
                                options, nullptr, sink);
  TriangleMesh hull;
  if (code == 0) {
    std::map<int, int> remap;  // input point id -> hull vertex index, in first-use order
    auto index_of = [&](vertexT* v) {
      const int id = qh_pointid(qh, v->point);
      auto [it, inserted] = remap.emplace(id, static_cast<int>(hull.vertices.size()));
      if (inserted) hull.vertices.push_back(mesh.vertices[static_cast<std::size_t>(id)]);
      return it->second;
    };
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3) continue;
      vertexT** v = reinterpret_cast<vertexT**>(&facet->vertices->e[0].p);
      Eigen::Vector3i tri(index_of(v[0]), index_of(v[1]), index_of(v[2]));
      // wind outward: the triangle's normal must agree with the facet's outward normal
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Eigen::Vector3d e1 = hull.vertices[tri[1]] - hull.vertices[tri[0]];
      const Eigen::Vector3d e2 = hull.vertices[tri[2]] - hull.vertices[tri[0]];
      if (e1.cross(e2).dot(n) < 0) std::swap(tri[1], tri[2]);
      hull.triangles.push_back(tri);
    }
  }
  int curlong = 0, totlong = 0;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &curlong, &totlong);
  if (sink != nullptr) std::fclose(sink);
  if (code != 0 || hull.triangles.empty()) {
    throw InputError(where + ": cannot build a convex hull (Qhull error " + std::to_string(code) +
                     "; are the points flat or collinear?)");
  }
  return hull;
}

}  // namespace ft::scenes
