#pragma once
// `generate-dataset export-tapvid DATASET --split S --out DIR [--points all|moving|N]`: the
// true videos of a split kept with --frames all, in TAP-Vid's layout, one .npz per (scene,
// future) at DIR/<split>/<scene>/f<NNN>.npz (docs/tapvid.md):
//   video          uint8   [T, H, W, 3]   the rendered frames, RGB
//   query_points   float32 [N, 3]         (t, y, x): t = 0, the frame-0 grid positions, px
//   target_points  float32 [N, T, 2]      (x, y) px at every frame, the exact tracks
//   occluded       bool    [N, T]         not visible (docs/format.md's visibility)
// Points: all (the Gy x Gx grid, row-major), moving (those more than 1 px of a 256 x 256
// frame from their frame-0 position at some frame) or N of them drawn without replacement
// from a seed of the scene and future (same N, same points), in grid order.
#include <filesystem>
#include <string>

namespace ft::generator {

struct TapVidExportConfig {
  std::filesystem::path dataset;  // the dataset root
  std::string split;
  std::filesystem::path out;
  std::string points = "all";  // all | moving | a count N >= 1
  int threads = 0;             // 0: all cores
};

struct TapVidExportSummary {
  int files = 0;
  long long points = 0;       // summed over the files
  std::filesystem::path dir;  // out/<split>
};

// Writes every file (each atomically). ft::InputError for a bad flag, a split that did not
// keep its frames, or N larger than the grid; ft::IoError for failed writes.
TapVidExportSummary ExportTapVid(const TapVidExportConfig& config);

}  // namespace ft::generator
