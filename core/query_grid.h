#pragma once
// The query grid (docs/format.md, "The query grid"): Gx x Gy points on a W x H px frame, point
// (gx, gy) at the centre of its whole-pixel cell, ((gx + 0.5) W / Gx, (gy + 0.5) H / Gy), in
// the continuous image coordinates whose pixel (i, j) has its centre at (i + 0.5, j + 0.5).
// The one definition the renderer's tracks, the benchmark's forecast inputs and the model use.
#include <string>
#include <vector>

namespace ft {

struct QueryGrid {
  int width = 0, height = 0;  // frame size, px
  int grid_x = 0, grid_y = 0;

  // Whether every cell is a whole number of pixels (what a dataset's grid must satisfy).
  bool Divides() const;
  // ft::InputError starting with `where` unless the grid is positive and Divides().
  void Check(const std::string& where) const;

  // The cell's size, px (whole pixels: the grid divides the frame).
  int CellX() const { return width / grid_x; }
  int CellY() const { return height / grid_y; }
  // Point gx's x and point gy's y, px: offset + cell * index, the offset half a cell.
  double X(int gx) const { return (gx + 0.5) * CellX(); }
  double Y(int gy) const { return (gy + 0.5) * CellY(); }
  // Every point as [Gy, Gx, 2] floats (x, y), row-major.
  std::vector<float> Points() const;
};

// The square grid of G x G points on a square frame of `resolution` px.
inline QueryGrid SquareQueryGrid(int resolution, int grid) {
  return {resolution, resolution, grid, grid};
}

}  // namespace ft
