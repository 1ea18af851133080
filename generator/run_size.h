#pragma once
// What a generate-dataset run needs, worked out from its flags before any work: the memory of
// each worker (the arrays of the scene it fills and its rendering buffers), of the whole
// process, and the disk its files take. `--dry-run` prints it; a run that cannot fit in the
// memory it may use is refused with the flags at fault, instead of failing halfway with an
// allocation error or being killed by the kernel. The figures are upper bounds: PNGs are
// counted at their raw pixel bytes (they compress), a scene at its preset's largest object
// count.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/system_resources.h"
#include "generator/generate_config.h"
#include "scenes/preset.h"

namespace ft::generator {

struct RunSize {
  std::string flags;  // the flags that size a scene: "--futures F --frames-per-future T ..."
  int scenes = 0;     // scenes this run (its shard) writes
  int workers = 0;    // worker threads at work at once
  // one scene's arrays in memory (tracks, visibility, poses, frame 0), by what they are
  std::vector<std::pair<std::string, std::int64_t>> scene_arrays;
  std::int64_t rendering = 0;   // one worker's rendering and track buffers
  std::int64_t per_worker = 0;  // a scene's arrays plus the rendering buffers
  std::int64_t process = 0;     // the program itself plus every worker
  // one scene's files on disk, by file (or kind of file)
  std::vector<std::pair<std::string, std::int64_t>> scene_files;
  std::int64_t disk = 0;  // every scene of the run
};

// The preset the run draws from: its name, the --config file, then the flags that override
// preset fields. Throws ft::InputError as GenerateDataset would.
scenes::PresetConfig ResolvePreset(const GenerateConfig& config);

// The sizes of `config`'s run (see above), from the flags and the resolved preset alone.
RunSize EstimateRunSize(const GenerateConfig& config, const scenes::PresetConfig& preset);

// The estimate as `--dry-run` prints it, one line per figure.
std::string DescribeRunSize(const RunSize& size);

// Throws ft::InputError when the run needs more memory than `limit`: when one worker cannot
// fit, naming --futures, --frames-per-future, --grid and --resolution and the largest arrays;
// when the workers together cannot, naming --threads.
void CheckRunFits(const GenerateConfig& config, const RunSize& size, const MemoryLimit& limit);

// A warning when the run's files may not fit in `free_bytes` of the file system of `out` ("" when
// they fit or the free space is unknown, free_bytes < 0).
std::string DiskWarning(const RunSize& size, std::int64_t free_bytes,
                        const std::filesystem::path& out);

}  // namespace ft::generator
