#include "benchmarks/methods/nearest_neighbour.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "core/npy.h"
#include "dataset/scene_files.h"

namespace ft::benchmarks {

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

std::shared_ptr<const TrainIndex> LoadTrainIndex(const dataset::Manifest& manifest,
                                                 const std::string& split) {
  if (!manifest.HasSplit(split)) {
    throw InputError("nearest-neighbour: '" + manifest.path().string() +
                     "' has no training split '" + split +
                     "' (generate one, e.g. generate-dataset --split " + split +
                     " --scenes 64, or pass --train-split)");
  }
  const dataset::SplitEntry& entry = manifest.Split(split);
  auto index = std::make_shared<TrainIndex>();
  index->split = split;
  index->frames = entry.frames;
  index->grid_y = entry.grid;
  index->grid_x = entry.grid;
  for (const dataset::SceneFiles& scene : dataset::SplitScenes(manifest, split)) {
    const Image8 image = scene.ReadImage();
    const NpyArray tracks = scene.ReadTracks();  // [F, T, Gy, Gx, 2], the split's sizes

    // future 0's displacements from frame 0
    const std::int64_t per_frame = std::int64_t{entry.grid} * entry.grid * 2;
    const float* x = tracks.Data<float>();
    std::vector<float> disp(static_cast<std::size_t>(entry.frames * per_frame));
    for (std::int64_t t = 0; t < entry.frames; ++t) {
      for (std::int64_t i = 0; i < per_frame; ++i) {
        disp[t * per_frame + i] = x[t * per_frame + i] - x[i];
      }
    }
    index->ids.push_back(scene.id());
    index->thumbs.push_back(Thumbnail(image));
    index->displacements.push_back(std::move(disp));
  }
  if (index->ids.empty()) {
    throw InputError("nearest-neighbour: training split '" + split + "' of '" +
                     manifest.root().string() + "' has no scenes");
  }
  return index;
}

std::vector<float> NearestNeighbourMethod::DoPredict(const ForecastInput& input) {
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

MethodFactory NearestNeighbourEntry() {
  MethodFactory f;
  f.role = MethodRole::kBaseline;
  f.rank = 1;
  f.in_default = true;
  f.resolve = [](const std::string&, const MethodContext& context) {
    ResolvedMethod m = NamedMethod("nearest-neighbour");
    std::shared_ptr<const TrainIndex> index =
        LoadTrainIndex(dataset::Manifest::Read(context.data), context.train_split);
    m.make = [index] { return std::make_unique<NearestNeighbourMethod>(index); };
    m.cache_key_fields = [split = context.train_split](const ForecastInput&) {
      return OrderedJson{{"train_split", split}};
    };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
