#include "benchmarks/nearest_neighbour.h"

#include <algorithm>
#include <numeric>

#include "benchmarks/eval_data.h"
#include "core/error.h"
#include "core/npy.h"
#include "dataset/manifest.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

std::vector<float> Thumbnail(const Image8& image) {
  FT_CHECK(image.channels == 3 && image.width > 0 && image.height > 0);
  std::vector<double> sum(kThumbSide * kThumbSide * 3, 0.0);
  std::vector<int> count(kThumbSide * kThumbSide, 0);
  // each pixel votes into the thumbnail cell that holds its centre
  for (int y = 0; y < image.height; ++y) {
    const int ty = std::min(kThumbSide - 1, y * kThumbSide / image.height);
    for (int x = 0; x < image.width; ++x) {
      const int tx = std::min(kThumbSide - 1, x * kThumbSide / image.width);
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3];
      const int cell = ty * kThumbSide + tx;
      for (int c = 0; c < 3; ++c) sum[cell * 3 + c] += p[c];
      ++count[cell];
    }
  }
  std::vector<float> thumb(sum.size(), 0.0f);
  for (std::size_t i = 0; i < thumb.size(); ++i) {
    const int n = count[i / 3];
    thumb[i] = n > 0 ? static_cast<float>(sum[i] / (255.0 * n)) : 0.0f;
  }
  return thumb;
}

std::vector<int> TrainIndex::Nearest(const std::vector<float>& thumb, int k) const {
  FT_CHECK(!thumbs.empty() && k >= 1);
  std::vector<double> dist(thumbs.size());
  for (std::size_t i = 0; i < thumbs.size(); ++i) {
    double d = 0.0;
    for (std::size_t j = 0; j < thumb.size(); ++j) {
      const double e = static_cast<double>(thumb[j]) - thumbs[i][j];
      d += e * e;
    }
    dist[i] = d;
  }
  std::vector<int> order(thumbs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist[a] < dist[b]; });
  std::vector<int> out(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) out[i] = order[static_cast<std::size_t>(i) % order.size()];
  return out;
}

std::shared_ptr<const TrainIndex> LoadTrainIndex(const fs::path& root, const std::string& split) {
  const fs::path manifest_path = root / "dataset.json";
  const OrderedJson m = dataset::ReadManifest(manifest_path);
  if (!m.at("splits").contains(split)) {
    throw InputError("nearest-neighbour: " + ("'" + manifest_path.string() + "'") +
                     " has no training split '" + split +
                     "' (generate one, e.g. generate-dataset --split " + split +
                     " --scenes 64, or pass --train-split)");
  }
  auto index = std::make_shared<TrainIndex>();
  index->split = split;
  for (const auto& scene : m["splits"][split].at("scenes")) {
    const std::string id = scene.at("id").get<std::string>();
    const fs::path dir = root / split / id;
    const Image8 image = ReadPng(dir / "image.png");
    if (image.channels != 3) {
      throw InputError("'" + (dir / "image.png").string() + "': expected an RGB image");
    }
    const fs::path tracks_path = dir / "tracks.npy";
    const NpyArray tracks = ReadNpy(tracks_path);
    const auto& sh = tracks.shape;
    if (tracks.dtype != DType::kFloat32 || sh.size() != 5 || sh[0] < 1 || sh[1] < 2 || sh[4] != 2) {
      throw InputError("'" + tracks_path.string() + "': expected float32 [F, T, Gy, Gx, 2], got " +
                       DTypeName(tracks.dtype) + " " + ShapeToString(sh));
    }
    if (index->ids.empty()) {
      index->frames = static_cast<int>(sh[1]);
      index->grid_y = static_cast<int>(sh[2]);
      index->grid_x = static_cast<int>(sh[3]);
    } else if (sh[1] != index->frames || sh[2] != index->grid_y || sh[3] != index->grid_x) {
      throw InputError("'" + tracks_path.string() + "': shape " + ShapeToString(sh) +
                       " differs in T or grid from the split's first scene");
    }

    // future 0's displacements from frame 0
    const std::int64_t per_frame = sh[2] * sh[3] * 2;
    const float* x = tracks.Data<float>();
    std::vector<float> disp(static_cast<std::size_t>(sh[1] * per_frame));
    for (std::int64_t t = 0; t < sh[1]; ++t) {
      for (std::int64_t i = 0; i < per_frame; ++i) {
        disp[t * per_frame + i] = x[t * per_frame + i] - x[i];
      }
    }
    index->ids.push_back(id);
    index->thumbs.push_back(Thumbnail(image));
    index->displacements.push_back(std::move(disp));
  }
  if (index->ids.empty()) {
    throw InputError("nearest-neighbour: training split '" + split + "' of '" + root.string() +
                     "' has no scenes");
  }
  return index;
}

std::vector<float> NearestNeighbourForecaster::DoPredict(const ForecastInput& input) {
  if (input.frames != index_->frames || input.grid_y != index_->grid_y ||
      input.grid_x != index_->grid_x) {
    throw InputError("nearest-neighbour: training split '" + index_->split +
                     "' has T = " + std::to_string(index_->frames) + " and a " +
                     std::to_string(index_->grid_y) + " x " + std::to_string(index_->grid_x) +
                     " grid, split '" + input.split + "' has T = " + std::to_string(input.frames) +
                     " and " + std::to_string(input.grid_y) + " x " + std::to_string(input.grid_x));
  }
  // sample k: the k-th nearest scene's motion, moved onto the query grid
  const std::vector<int> nearest = index_->Nearest(Thumbnail(*input.frame0), input.samples);
  const std::size_t per_frame = input.query.size();
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(input.OutputFloats()));
  for (int n : nearest) {
    const std::vector<float>& disp = index_->displacements[n];
    for (int t = 0; t < input.frames; ++t) {
      for (std::size_t i = 0; i < per_frame; ++i) {
        out.push_back(input.query[i] + disp[t * per_frame + i]);
      }
    }
  }
  return out;
}

}  // namespace ft::benchmarks
