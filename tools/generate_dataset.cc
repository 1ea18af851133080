// generate-dataset: writes a futuretracks dataset (docs/format.md), previews, verifies, merges and
// views one. Exit codes: core/tool_main.h.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <optional>

#include "core/byte_size.h"
#include "core/error.h"
#include "core/malloc_policy.h"
#include "core/shard.h"
#include "core/shared_library.h"
#include "core/stop_signal.h"
#include "core/system_resources.h"
#include "core/tool_main.h"
#include "core/version.h"
#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "generator/generator.h"
#include "generator/run_size.h"
#include "generator/tapvid_export.h"
#include "preview/preview.h"
#include "preview/preview_library.h"
#include "scenes/preset.h"
#include "sim/engine_registry.h"
#include "tools/parse_flags.h"
#include "viewer/viewer.h"

namespace {

// The sizes of the run against the memory it may use and the disk space it has, before any
// work (generator/run_size.h): a run that cannot fit is refused (ft::InputError naming the
// flags), too little disk space is warned of. Returns false for a dry run, which prints the
// figures and stops.
bool CheckSizes(const ft::generator::GenerateConfig& c, const std::string& max_memory,
                bool dry_run) {
  ft::generator::Validate(c);
  const ft::generator::RunSize size =
      ft::generator::EstimateRunSize(c, ft::generator::ResolvePreset(c));
  const ft::MemoryLimit limit =
      max_memory.empty()
          ? ft::ProcessMemoryLimit()
          : ft::MemoryLimit{ft::ParseByteSize(max_memory, "--max-memory"), "--max-memory"};
  const std::int64_t free_disk = ft::FreeDiskBytes(c.out);
  if (dry_run) {
    std::printf("%smemory allowed: %s (%s)\ndisk free: %s\n",
                ft::generator::DescribeRunSize(size).c_str(), ft::FormatBytes(limit.bytes).c_str(),
                limit.source.c_str(),
                free_disk < 0 ? "unknown" : ft::FormatBytes(free_disk).c_str());
  }
  ft::generator::CheckRunFits(c, size, limit);
  const std::string warning = ft::generator::DiskWarning(size, free_disk, c.out);
  if (!warning.empty()) std::fprintf(stderr, "generate-dataset: warning: %s\n", warning.c_str());
  if (dry_run) std::printf("the run fits: nothing written (--dry-run)\n");
  return !dry_run;
}

// The generator itself: its flags, some of whose defaults depend on the split.
struct GenerateFlags {
  ft::generator::GenerateConfig config;
  std::optional<int> scenes, futures;
  std::optional<std::string> frames, preset;
  std::string shard, outputs = "rgb,mask", max_memory;
  bool list = false, dry_run = false;
};

void AddGenerateFlags(CLI::App& app, GenerateFlags& f) {
  ft::generator::GenerateConfig& c = f.config;
  app.add_option("--out", c.out, "dataset root directory (created if missing)");
  app.add_option("--split", c.split, "split name: train, eval-id, eval-ood or your own")
      ->capture_default_str();
  app.add_option("--preset", f.preset, "scene preset (default: movi-a; eval-ood: movi-a-ood)");
  app.add_option("--config", c.config_file, "JSON file overriding preset fields");
  app.add_option("--scenes", f.scenes, "number of scenes (default: train 1, eval-* 16)");
  app.add_option("--start", c.start, "index of the first scene")->capture_default_str();
  app.add_option("--futures", f.futures, "futures per scene (default: train 1, eval-* 64)");
  app.add_option("--engine", c.engine, "physics engine")->capture_default_str();
  app.add_option("--seed", c.seed, "dataset seed")->capture_default_str();
  app.add_option("--frames", f.frames,
                 "frames kept on disk: all|first|none (default: train first, eval-* all)");
  app.add_option("--outputs", f.outputs,
                 "per-future outputs: rgb,mask,depth,flow,events or all (rgb, mask: the kept "
                 "frames' PNGs)")
      ->capture_default_str();
  app.add_option("--threads", c.threads, "worker threads (output is identical for any count)")
      ->capture_default_str();
  app.add_option("--resolution", c.resolution, "image width = height in px (default 256)");
  app.add_option("--grid", c.grid, "query grid Gx = Gy; must divide the resolution")
      ->capture_default_str();
  app.add_option("--frames-per-future", c.frames_per_future, "frames T per future (default 24)");
  app.add_option("--mesh-dir", c.mesh_dir,
                 "folder of OBJ/STL/PLY/glTF meshes joining the shape pool");
  app.add_option("--shard", f.shard, "generate only scenes with index % N == i (i/N)");
  app.add_flag("--list", f.list, "list engines and presets, then exit");
  app.add_flag("--dry-run", f.dry_run,
               "print the memory and disk the run needs and whether it fits, write nothing");
  app.add_option("--max-memory", f.max_memory,
                 "refuse a run needing more memory than this (e.g. 8G; default: what the "
                 "machine, the cgroup and ulimit -v allow)");
}

void PrintEnginesAndPresets() {
  std::cout << "engines:\n";
  for (const auto& e : ft::sim::Engines().entries())
    std::cout << "  " << e.name << "  " << e.description << "\n";
  std::cout << "presets:\n";
  for (const auto& p : ft::scenes::PresetNames()) std::cout << "  " << p << "\n";
}

void RunGenerate(GenerateFlags& f) {
  ft::generator::GenerateConfig& c = f.config;
  const ft::generator::SplitDefaults d = ft::generator::DefaultsForSplit(c.split);
  c.scenes = f.scenes.value_or(d.scenes);
  c.futures = f.futures.value_or(d.futures);
  c.frames = f.frames ? ft::dataset::FramesKeptFromName(*f.frames) : d.frames;
  c.preset = f.preset.value_or(d.preset);
  c.outputs = ft::generator::ParseOutputs(f.outputs);
  if (!f.shard.empty()) {
    const ft::Shard sh = ft::ParseShard(f.shard);
    c.shard_index = sh.index;
    c.shard_count = sh.count;
  }
  if (!CheckSizes(c, f.max_memory, f.dry_run)) return;  // a dry run ends here
  const ft::generator::GenerateSummary s = ft::generator::GenerateDataset(c);
  if (s.scenes_kept > 0 && s.scenes_written == 0) {
    std::printf("all %d scene(s) of split '%s' in %s were already complete: nothing generated\n",
                s.scenes_kept, c.split.c_str(), s.split_dir.c_str());
  } else if (s.scenes_kept > 0) {
    std::printf("kept %d complete scene(s) from an earlier run\n", s.scenes_kept);
  }
  if (s.scenes_written > 0 || s.scenes_kept == 0) {
    std::printf("wrote %d scene(s) of split '%s' to %s in %.2f s\n", s.scenes_written,
                c.split.c_str(), s.split_dir.c_str(), s.seconds);
  }
  std::printf("manifest: %s\n", s.manifest.c_str());
}

// generate-dataset preview SCENE_DIR: an MP4 and a trajectory PNG of one future
struct PreviewFlags {
  CLI::App* command = nullptr;
  std::string scene, out;
  ft::preview::PreviewOptions options;
};

void AddPreviewCommand(CLI::App& app, PreviewFlags& f) {
  f.command =
      app.add_subcommand("preview", "write an MP4 and a trajectory PNG of a generated scene");
  f.command->add_option("scene_dir", f.scene, "a generated scene directory")->required();
  f.command->add_option("--future", f.options.future, "which future")->capture_default_str();
  f.command->add_option("--stride", f.options.stride, "draw every n-th grid point")
      ->capture_default_str();
  f.command->add_option("--preview-out", f.out, "output folder (default: the scene directory)");
}

void RunPreview(const PreviewFlags& f) {
  // OpenCV's video writer is loaded only here (preview/preview_library.h)
  const auto& api = ft::LoadProgramLibraryApi<ft::preview::PreviewApi>(
      ft::preview::kPreviewLibrary, ft::preview::kPreviewEntry, "the preview writer");
  const auto files = api.write_preview(f.scene, f.out.empty() ? f.scene : f.out, f.options);
  std::printf("wrote %s\nwrote %s\n", files.video.c_str(), files.trajectories.c_str());
  if (!files.flow.empty()) std::printf("wrote %s\n", files.flow.c_str());
}

// generate-dataset verify DIR: exit 2 listing every problem
int RunVerify(const std::string& dir) {
  long files = 0;
  const auto problems = ft::dataset::VerifyDataset(dir, &files);
  for (const auto& p : problems) std::fprintf(stderr, "generate-dataset verify: %s\n", p.c_str());
  if (!problems.empty()) {
    std::fprintf(stderr, "generate-dataset verify: %zu problem(s) in %s\n", problems.size(),
                 dir.c_str());
    return ft::kExitBadInput;
  }
  std::printf("verified %ld files of %s: all match the manifest\n", files, dir.c_str());
  return ft::kExitSuccess;
}

// generate-dataset merge DIR
void RunMerge(const std::string& dir) {
  const int n = ft::dataset::MergeShardManifests(dir);
  if (n == 0) {
    std::printf("nothing to merge: no shard manifests left in %s, and %s exists\n", dir.c_str(),
                ft::dataset::ManifestPath(dir).c_str());
  } else {
    std::printf("merged %d shard manifest(s) into %s\n", n, ft::dataset::ManifestPath(dir).c_str());
  }
}

// generate-dataset export-tapvid DIR --split S --out OUT [--points all|moving|N]
CLI::App* AddTapVidCommand(CLI::App& app, ft::generator::TapVidExportConfig& c) {
  CLI::App* tapvid = app.add_subcommand(
      "export-tapvid", "write a split's true videos and tracks as TAP-Vid .npz files");
  tapvid->add_option("dataset", c.dataset, "dataset root")->required();
  tapvid->add_option("--split", c.split, "a split kept with --frames all")->required();
  tapvid->add_option("--out", c.out, "output folder: <out>/<split>/<scene>/fNNN.npz")->required();
  tapvid->add_option("--points", c.points, "all | moving | N (a seeded sample)")
      ->capture_default_str();
  tapvid->add_option("--threads", c.threads, "worker threads, 0 = all cores")
      ->capture_default_str();
  return tapvid;
}

void RunTapVid(const ft::generator::TapVidExportConfig& c) {
  const auto s = ft::generator::ExportTapVid(c);
  std::printf("wrote %d TAP-Vid file(s), %lld query points, to %s\n", s.files, s.points,
              s.dir.c_str());
}

// generate-dataset view DATASET [--split S] [--out DIR]: a static page for a browser
CLI::App* AddViewCommand(CLI::App& app, ft::viewer::ViewerConfig& c) {
  CLI::App* view = app.add_subcommand("view", "write a page for looking at a split in a browser");
  view->add_option("dataset", c.dataset, "dataset root")->required();
  view->add_option("--split", c.split, "the split to view")->capture_default_str();
  view->add_option("--out", c.out, "the viewer's folder (default: DATASET/<split>.view)");
  view->add_option("--threads", c.threads, "worker threads, 0 = all cores")->capture_default_str();
  return view;
}

void RunView(const ft::viewer::ViewerConfig& c) {
  const ft::dataset::ManifestSnapshot one_state;  // of a dataset extended meanwhile
  const auto s = ft::viewer::WriteViewer(c);
  std::printf(
      "checked %ld files against the manifest; wrote the viewer of %d scene(s), %d "
      "future(s), in %.2f s: %s\n",
      s.files_checked, s.scenes, s.futures, s.seconds, s.page.c_str());
}

int Run(int argc, char** argv) {
  CLI::App app{"generate-dataset: simulate, render and export futuretracks scenes"};
  app.set_version_flag("--version", std::string("futuretracks generate-dataset ") + ft::kVersion);
  app.footer(ft::ExitCodeHelp());
  GenerateFlags generate;
  AddGenerateFlags(app, generate);
  PreviewFlags preview;
  AddPreviewCommand(app, preview);
  std::string verify_dir, merge_dir;
  CLI::App* verify = app.add_subcommand("verify", "check a dataset's files against its manifest");
  verify->add_option("dir", verify_dir, "dataset root")->required();
  CLI::App* merge = app.add_subcommand("merge", "join the shard manifests of a dataset root");
  merge->add_option("dir", merge_dir, "dataset root")->required();
  ft::generator::TapVidExportConfig tapvid_config;
  CLI::App* tapvid = AddTapVidCommand(app, tapvid_config);
  ft::viewer::ViewerConfig view_config;
  CLI::App* view = AddViewCommand(app, view_config);
  if (const std::optional<int> exit = ft::tools::ParseFlags(app, argc, argv, "generate-dataset"))
    return *exit;
  if (verify->parsed()) return RunVerify(verify_dir);
  if (merge->parsed()) {
    RunMerge(merge_dir);
  } else if (tapvid->parsed()) {
    RunTapVid(tapvid_config);
  } else if (view->parsed()) {
    RunView(view_config);
  } else if (preview.command->parsed()) {
    RunPreview(preview);
  } else if (generate.list) {
    PrintEnginesAndPresets();
  } else {
    RunGenerate(generate);
  }
  return ft::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  ft::InstallStopHandlers();     // SIGINT, SIGTERM: a clean stop (core/stop_signal.h)
  ft::KeepLargeBuffersInHeap();  // rendering's per-frame buffers (core/malloc_policy.h)
  return ft::RunToolBody("generate-dataset", [&] { return Run(argc, argv); });
}
