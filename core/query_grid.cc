#include "core/query_grid.h"

#include "core/error.h"

namespace ft {

bool QueryGrid::Divides() const {
  return grid_x > 0 && grid_y > 0 && width > 0 && height > 0 && width % grid_x == 0 &&
         height % grid_y == 0;
}

void QueryGrid::Check(const std::string& where) const {
  const std::string grid = std::to_string(grid_x) + "x" + std::to_string(grid_y);
  if (grid_x < 1 || grid_y < 1) throw InputError(where + "grid " + grid + " must be positive");
  if (!Divides())
    throw InputError(where + "grid " + grid + " does not divide the resolution " +
                     std::to_string(width) + "x" + std::to_string(height) +
                     " (each query point sits at the centre of a whole cell)");
}

std::vector<float> QueryGrid::Points() const {
  FT_CHECK(grid_x > 0 && grid_y > 0);
  std::vector<float> q(static_cast<std::size_t>(grid_y) * grid_x * 2);
  for (int gy = 0; gy < grid_y; ++gy)
    for (int gx = 0; gx < grid_x; ++gx) {
      float* p = &q[(static_cast<std::size_t>(gy) * grid_x + gx) * 2];
      p[0] = static_cast<float>(X(gx));
      p[1] = static_cast<float>(Y(gy));
    }
  return q;
}

}  // namespace ft
