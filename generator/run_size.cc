#include "generator/run_size.h"

#include <algorithm>

#include "core/byte_size.h"
#include "core/error.h"

namespace ft::generator {

namespace {

// The program with its libraries and OSMesa, before any scene (measured: about 170 MB).
constexpr std::int64_t kProgramBytes = 200'000'000;
constexpr std::int64_t kNpyHeader = 128;

std::int64_t Sum(const std::vector<std::pair<std::string, std::int64_t>>& parts) {
  std::int64_t total = 0;
  for (const auto& [name, bytes] : parts) total += bytes;
  return total;
}

std::string List(const std::vector<std::pair<std::string, std::int64_t>>& parts) {
  std::string s;
  for (const auto& [name, bytes] : parts) {
    if (bytes > 0) s += (s.empty() ? "" : ", ") + name + " " + FormatBytes(bytes);
  }
  return s;
}

int ScenesOfTheRun(const GenerateConfig& c) {
  int n = 0;
  for (int i = c.start; i < c.start + c.scenes; ++i) n += i % c.shard_count == c.shard_index;
  return n;
}

std::string Dims(const GenerateConfig& c, const scenes::PresetConfig& p) {
  return "--futures " + std::to_string(c.futures) + " --frames-per-future " +
         std::to_string(p.timing.frames) + " --grid " + std::to_string(c.grid) + " --resolution " +
         std::to_string(p.camera.width);
}

}  // namespace

scenes::PresetConfig ResolvePreset(const GenerateConfig& config) {
  scenes::PresetConfig preset = scenes::PresetByName(config.preset);
  if (!config.config_file.empty()) scenes::ApplyConfigFile(config.config_file, &preset);
  ApplyToPreset(config, &preset);
  scenes::Validate(preset, "preset '" + config.preset + "'");
  return preset;
}

RunSize EstimateRunSize(const GenerateConfig& c, const scenes::PresetConfig& p) {
  const std::int64_t f = c.futures, t = p.timing.frames, g = c.grid, n = p.max_objects;
  const std::int64_t ft = f * t, gg = g * g, px = std::int64_t{p.camera.width} * p.camera.height;
  const Outputs& o = c.outputs;
  const bool all_frames = c.frames == dataset::FramesKept::kAll && (o.rgb || o.mask);
  const bool depth_flow = o.depth || o.flow;
  RunSize s;
  s.flags = Dims(c, p);
  s.scenes = ScenesOfTheRun(c);
  s.workers = static_cast<int>(std::min<std::int64_t>(c.threads, std::int64_t{s.scenes} * f));
  s.scene_arrays = {{"tracks", ft * gg * 2 * 4},
                    {"visibility", ft * gg},
                    {"poses", ft * n * 7 * 8},
                    {"frame 0", px * 4}};
  // one future rendered: its frames (every one, or frame 0), the renderer's buffers, the
  // future's tracks and the query points' surface, the depth and flow passes
  const std::int64_t rendered = all_frames || depth_flow ? t : 1;
  s.rendering = rendered * px * (4 + (depth_flow ? 4 : 0)) + px * 13 + t * gg * 9 + gg * 52 +
                (depth_flow ? t * px * 20 + px * 64 : 0);
  s.per_worker = Sum(s.scene_arrays) + s.rendering;
  s.process = kProgramBytes + s.workers * s.per_worker;

  s.scene_files = {{"tracks.npy", kNpyHeader + ft * gg * 2 * 4},
                   {"visible.npy", kNpyHeader + ft * gg},
                   {"poses.npy", kNpyHeader + ft * n * 7 * 4},
                   {"query_objects.npy", kNpyHeader + gg},
                   {"image.png, mask.png", px * 4},
                   {"scene.json", 4096 + f * (256 + n * 96)}};
  if (c.frames == dataset::FramesKept::kAll && o.rgb)
    s.scene_files.push_back({"frame PNGs", ft * px * 3});
  if (c.frames == dataset::FramesKept::kAll && o.mask)
    s.scene_files.push_back({"mask PNGs", ft * px});
  if (o.depth) s.scene_files.push_back({"depth.npy", f * (kNpyHeader + t * px * 4)});
  if (o.flow) s.scene_files.push_back({"flow .npy", f * 2 * (kNpyHeader + t * px * 8)});
  if (o.events) s.scene_files.push_back({"events.json", f * 16384});
  s.disk = s.scenes * Sum(s.scene_files);
  return s;
}

std::string DescribeRunSize(const RunSize& s) {
  return "memory per worker: " + FormatBytes(s.per_worker) + " (one scene's " +
         List(s.scene_arrays) + "; rendering " + FormatBytes(s.rendering) + ")\n" +
         "memory of the run: " + FormatBytes(s.process) + " (" + std::to_string(s.workers) +
         " worker(s) and " + FormatBytes(kProgramBytes) + " for the program)\n" + "disk: at most " +
         FormatBytes(s.disk) + " for " + std::to_string(s.scenes) + " scene(s), each " +
         FormatBytes(Sum(s.scene_files)) + " (" + List(s.scene_files) +
         "; PNGs at their raw size)\n";
}

void CheckRunFits(const GenerateConfig& c, const RunSize& s, const MemoryLimit& limit) {
  const std::string allowed =
      "more than the " + FormatBytes(limit.bytes) + " allowed by " + limit.source;
  if (kProgramBytes + s.per_worker > limit.bytes) {
    throw InputError(s.flags + ": one scene needs " + FormatBytes(s.per_worker) + " in memory (" +
                     List(s.scene_arrays) + "; rendering " + FormatBytes(s.rendering) + "), " +
                     allowed + "; lower --futures, --grid or --frames-per-future");
  }
  if (s.process > limit.bytes) {
    const std::int64_t fit = (limit.bytes - kProgramBytes) / s.per_worker;
    throw InputError("--threads " + std::to_string(c.threads) + ": " + std::to_string(s.workers) +
                     " workers need " + FormatBytes(s.process) + " in memory (" +
                     FormatBytes(s.per_worker) + " each and " + FormatBytes(kProgramBytes) +
                     " for the program), " + allowed + "; use --threads " + std::to_string(fit) +
                     " or fewer");
  }
}

std::string DiskWarning(const RunSize& s, std::int64_t free_bytes,
                        const std::filesystem::path& out) {
  if (free_bytes < 0 || s.disk <= free_bytes) return "";
  return "the run writes up to " + FormatBytes(s.disk) + " (PNGs counted at their raw size), " +
         "and the file system of '" + out.string() + "' has " + FormatBytes(free_bytes) +
         " free: it may fill up (a rerun after that resumes)";
}

}  // namespace ft::generator
