#include "benchmarks/external_predictions.h"

#include <cmath>
#include <sstream>

#include "benchmarks/prediction_cache.h"
#include "core/error.h"
#include "core/npy.h"

namespace ft::benchmarks {
namespace fs = std::filesystem;

namespace {

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// "expected float32 [K, T, Gy, Gx, 2] = [4, 24, 16, 16, 2]".
std::string Expected(const ForecastInput& input) {
  return "expected float32 [K, T, Gy, Gx, 2] = " + input.OutputShapeString();
}

// Whether `path` lies inside `root` (both canonical).
bool Inside(const fs::path& path, const fs::path& root) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (p == path.end() || *r != *p) return false;
  }
  return true;
}

// The first symlink on the way from `root` to `path` (lexically below root), or empty.
fs::path FirstSymlink(const fs::path& root, const fs::path& relative) {
  fs::path walk = root;
  std::error_code ec;
  for (const auto& part : relative) {
    walk /= part;
    if (fs::is_symlink(fs::symlink_status(walk, ec))) return walk;
  }
  return {};
}

fs::path CanonicalFolder(const fs::path& dir) {
  std::error_code ec;
  const fs::path root = fs::canonical(dir, ec);
  if (ec) {
    throw InputError("predictions folder " + Quote(dir) + ": " + ec.message() + "; expected " +
                     "<dir>/<split>/<scene>/tracks.npy files");
  }
  return root;
}

std::string FileName(const fs::path& path, const ForecastInput& input) {
  return Quote(path) + " (scene " + input.split + "/" + input.scene_id + ")";
}

// Where `path` (a file below `dir`, canonical `root`) really is; ft::InputError when that is
// outside the folder.
fs::path CheckInside(const fs::path& dir, const fs::path& root, const fs::path& path,
                     const std::string& where, const ForecastInput& input) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec || !Inside(real, root)) {
    const fs::path link = FirstSymlink(dir, path.lexically_relative(dir));
    throw InputError(where + ": resolves to " + Quote(ec ? fs::path("?") : real) +
                     ", outside the predictions folder " + Quote(root) +
                     (link.empty() ? std::string() : " (through the symlink " + Quote(link) + ")") +
                     "; " + Expected(input) + " inside it");
  }
  return real;
}

// Values: finite everywhere.
void CheckFinite(const float* x, const std::vector<std::int64_t>& shape, const std::string& where,
                 const ForecastInput& input) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) {
      std::int64_t rest = i;
      std::vector<std::int64_t> index(shape.size());
      for (std::size_t d = shape.size(); d-- > 0;) {
        index[d] = rest % shape[d];
        rest /= shape[d];
      }
      std::ostringstream value;
      value << x[i];
      throw InputError(where + ": non-finite value " + value.str() + " at " + ShapeToString(index) +
                       "; " + Expected(input) + " with finite pixel coordinates");
    }
  }
}

std::vector<std::int64_t> OutputShape(const ForecastInput& input) {
  return {input.samples, input.frames, input.grid_y, input.grid_x, 2};
}

}  // namespace

fs::path ExternalPredictionPath(const fs::path& dir, const std::string& split,
                                const std::string& scene_id) {
  return dir / split / scene_id / "tracks.npy";
}

std::vector<float> ReadExternalPrediction(const fs::path& dir, const ForecastInput& input) {
  const fs::path path = ExternalPredictionPath(dir, input.split, input.scene_id);
  const fs::path root = CanonicalFolder(dir);
  const std::string where = FileName(path, input);

  // the file, and where it really is
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec)) || ec) {
    throw InputError(where + ": missing; " + Expected(input));
  }
  const fs::path real = CheckInside(dir, root, path, where, input);
  if (!fs::is_regular_file(real, ec)) {
    throw InputError(where + ": not a regular file; " + Expected(input));
  }

  // dtype, shape, values
  NpyArray a;
  try {
    a = ReadNpy(real);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what() + "; " + Expected(input));
  }
  const std::vector<std::int64_t> want = OutputShape(input);
  if (a.dtype != DType::kFloat32 || a.shape != want) {
    throw InputError(where + ": got " + DTypeName(a.dtype) + " " + ShapeToString(a.shape) + ", " +
                     Expected(input));
  }
  const float* x = a.Data<float>();
  CheckFinite(x, want, where, input);
  return std::vector<float>(x, x + a.NumElements());
}

void WriteExternalPrediction(const fs::path& dir, const ForecastInput& input, const float* tracks) {
  const fs::path path = ExternalPredictionPath(dir, input.split, input.scene_id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path root = CanonicalFolder(dir);
  const std::string where = FileName(path, input);
  const fs::path real = CheckInside(dir, root, path, where, input);
  if (fs::exists(real, ec) && !fs::is_regular_file(real, ec)) {
    throw InputError(where + ": not a regular file; " + Expected(input));
  }
  const std::vector<std::int64_t> shape = OutputShape(input);
  CheckFinite(tracks, shape, where, input);
  fs::create_directories(real.parent_path(), ec);
  if (ec) {
    throw IoError(where + ": cannot create '" + real.parent_path().string() + "': " + ec.message());
  }
  WriteNpy(real, DType::kFloat32, shape, tracks);
}

ExternalForecaster::ExternalForecaster(std::string name, const fs::path& dir)
    : name_(std::move(name)), dir_(dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("external:" + name_ + ": predictions folder " + Quote(dir) +
                     " does not exist (expected <dir>/<split>/<scene>/tracks.npy files)");
  }
}

std::vector<float> ExternalForecaster::DoPredict(const ForecastInput& input) {
  return ReadExternalPrediction(dir_, input);
}

MethodFactory ExternalMethod() {
  MethodFactory f;
  f.takes_argument = true;
  f.resolve = [](const std::string& argument, const MethodContext&) {
    // <name>=<dir>
    const std::size_t eq = argument.find('=');
    const std::string name = eq == std::string::npos ? "" : argument.substr(0, eq);
    const fs::path dir = eq == std::string::npos ? "" : argument.substr(eq + 1);
    const bool name_ok = !name.empty() && name.size() <= 64 &&
                         name.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                             std::string::npos;
    if (!name_ok || dir.empty()) {
      throw InputError("method 'external:" + argument +
                       "': expected external:<name>=<dir>, <name> of letters, digits, '.', '-' "
                       "or '_' (e.g. external:mine=preds/)");
    }
    ResolvedMethod m = NamedMethod(kExternalPrefix + name);
    m.spec = kExternalPrefix + argument;
    ExternalForecaster probe(name, dir);  // the folder must exist
    m.make = [name, dir] { return std::make_unique<ExternalForecaster>(name, dir); };
    m.cache_key_fields = [dir](const ForecastInput& input) {
      return OrderedJson{
          {"file", FileStamp(ExternalPredictionPath(dir, input.split, input.scene_id))}};
    };
    m.check_input = [dir](const ForecastInput& input) { ReadExternalPrediction(dir, input); };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
