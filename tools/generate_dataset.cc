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

int Run(int argc, char** argv) {
  CLI::App app{"generate-dataset: simulate, render and export futuretracks scenes"};
  app.set_version_flag("--version", std::string("futuretracks generate-dataset ") + ft::kVersion);
  app.footer(ft::ExitCodeHelp());
  ft::generator::GenerateConfig c;
  std::optional<int> scenes, futures;
  std::optional<std::string> frames, preset;
  std::string shard, outputs = "rgb,mask";
  bool list = false, dry_run = false;
  std::string max_memory;
  app.add_option("--out", c.out, "dataset root directory (created if missing)");
  app.add_option("--split", c.split, "split name: train, eval-id, eval-ood or your own")
      ->capture_default_str();
  app.add_option("--preset", preset, "scene preset (default: movi-a; eval-ood: movi-a-ood)");
  app.add_option("--config", c.config_file, "JSON file overriding preset fields");
  app.add_option("--scenes", scenes, "number of scenes (default: train 1, eval-* 16)");
  app.add_option("--start", c.start, "index of the first scene")->capture_default_str();
  app.add_option("--futures", futures, "futures per scene (default: train 1, eval-* 64)");
  app.add_option("--engine", c.engine, "physics engine")->capture_default_str();
  app.add_option("--seed", c.seed, "dataset seed")->capture_default_str();
  app.add_option("--frames", frames,
                 "frames kept on disk: all|first|none (default: train first, eval-* all)");
  app.add_option("--outputs", outputs,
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
  app.add_option("--shard", shard, "generate only scenes with index % N == i (i/N)");
  app.add_flag("--list", list, "list engines and presets, then exit");
  app.add_flag("--dry-run", dry_run,
               "print the memory and disk the run needs and whether it fits, write nothing");
  app.add_option("--max-memory", max_memory,
                 "refuse a run needing more memory than this (e.g. 8G; default: what the "
                 "machine, the cgroup and ulimit -v allow)");

  // generate-dataset preview SCENE_DIR: an MP4 and a trajectory PNG of one future
  CLI::App* preview =
      app.add_subcommand("preview", "write an MP4 and a trajectory PNG of a generated scene");
  std::string preview_scene, preview_out;
  ft::preview::PreviewOptions preview_options;
  preview->add_option("scene_dir", preview_scene, "a generated scene directory")->required();
  preview->add_option("--future", preview_options.future, "which future")->capture_default_str();
  preview->add_option("--stride", preview_options.stride, "draw every n-th grid point")
      ->capture_default_str();
  preview->add_option("--preview-out", preview_out, "output folder (default: the scene directory)");
  // generate-dataset verify DIR / merge DIR
  CLI::App* verify = app.add_subcommand("verify", "check a dataset's files against its manifest");
  std::string verify_dir;
  verify->add_option("dir", verify_dir, "dataset root")->required();
  CLI::App* merge = app.add_subcommand("merge", "join the shard manifests of a dataset root");
  std::string merge_dir;
  merge->add_option("dir", merge_dir, "dataset root")->required();
  // generate-dataset export-tapvid DIR --split S --out OUT [--points all|moving|N]
  CLI::App* tapvid = app.add_subcommand(
      "export-tapvid", "write a split's true videos and tracks as TAP-Vid .npz files");
  ft::generator::TapVidExportConfig tapvid_config;
  tapvid->add_option("dataset", tapvid_config.dataset, "dataset root")->required();
  tapvid->add_option("--split", tapvid_config.split, "a split kept with --frames all")->required();
  tapvid->add_option("--out", tapvid_config.out, "output folder: <out>/<split>/<scene>/fNNN.npz")
      ->required();
  tapvid->add_option("--points", tapvid_config.points, "all | moving | N (a seeded sample)")
      ->capture_default_str();
  tapvid->add_option("--threads", tapvid_config.threads, "worker threads, 0 = all cores")
      ->capture_default_str();
  // generate-dataset view DATASET [--split S] [--out DIR]: a static page for a browser
  CLI::App* view = app.add_subcommand("view", "write a page for looking at a split in a browser");
  ft::viewer::ViewerConfig view_config;
  view->add_option("dataset", view_config.dataset, "dataset root")->required();
  view->add_option("--split", view_config.split, "the split to view")->capture_default_str();
  view->add_option("--out", view_config.out, "the viewer's folder (default: DATASET/<split>.view)");
  view->add_option("--threads", view_config.threads, "worker threads, 0 = all cores")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return ft::ReportFailure("generate-dataset", ft::kExitBadInput,
                             std::string(e.what()) + " (see --help)");
  }
  if (verify->parsed()) {
    long files = 0;
    const auto problems = ft::dataset::VerifyDataset(verify_dir, &files);
    for (const auto& p : problems) std::fprintf(stderr, "generate-dataset verify: %s\n", p.c_str());
    if (!problems.empty()) {
      std::fprintf(stderr, "generate-dataset verify: %zu problem(s) in %s\n", problems.size(),
                   verify_dir.c_str());
      return ft::kExitBadInput;
    }
    std::printf("verified %ld files of %s: all match the manifest\n", files, verify_dir.c_str());
    return 0;
  }
  if (merge->parsed()) {
    const int n = ft::dataset::MergeShardManifests(merge_dir);
    if (n == 0) {
      std::printf("nothing to merge: no shard manifests left in %s, and %s exists\n",
                  merge_dir.c_str(), ft::dataset::ManifestPath(merge_dir).c_str());
    } else {
      std::printf("merged %d shard manifest(s) into %s\n", n,
                  ft::dataset::ManifestPath(merge_dir).c_str());
    }
    return 0;
  }
  if (tapvid->parsed()) {
    const auto s = ft::generator::ExportTapVid(tapvid_config);
    std::printf("wrote %d TAP-Vid file(s), %lld query points, to %s\n", s.files, s.points,
                s.dir.c_str());
    return 0;
  }
  if (view->parsed()) {
    const ft::dataset::ManifestSnapshot one_state;  // of a dataset extended meanwhile
    const auto s = ft::viewer::WriteViewer(view_config);
    std::printf(
        "checked %ld files against the manifest; wrote the viewer of %d scene(s), %d "
        "future(s), in %.2f s: %s\n",
        s.files_checked, s.scenes, s.futures, s.seconds, s.page.c_str());
    return 0;
  }
  if (preview->parsed()) {
    // OpenCV's video writer is loaded only here (preview/preview_library.h)
    const auto& api = ft::LoadProgramLibraryApi<ft::preview::PreviewApi>(
        ft::preview::kPreviewLibrary, ft::preview::kPreviewEntry, "the preview writer");
    const auto files = api.write_preview(
        preview_scene, preview_out.empty() ? preview_scene : preview_out, preview_options);
    std::printf("wrote %s\nwrote %s\n", files.video.c_str(), files.trajectories.c_str());
    if (!files.flow.empty()) std::printf("wrote %s\n", files.flow.c_str());
    return 0;
  }
  if (list) {
    std::cout << "engines:\n";
    for (const auto& e : ft::sim::Engines().entries())
      std::cout << "  " << e.name << "  " << e.description << "\n";
    std::cout << "presets:\n";
    for (const auto& p : ft::scenes::PresetNames()) std::cout << "  " << p << "\n";
    return 0;
  }

  const ft::generator::SplitDefaults d = ft::generator::DefaultsForSplit(c.split);
  c.scenes = scenes.value_or(d.scenes);
  c.futures = futures.value_or(d.futures);
  c.frames = frames ? ft::generator::FramesKeptFromName(*frames) : d.frames;
  c.preset = preset.value_or(d.preset);
  c.outputs = ft::generator::ParseOutputs(outputs);
  if (!shard.empty()) {
    const ft::Shard sh = ft::ParseShard(shard);
    c.shard_index = sh.index;
    c.shard_count = sh.count;
  }

  if (!CheckSizes(c, max_memory, dry_run)) return 0;  // a dry run ends here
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
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ft::InstallStopHandlers();     // SIGINT, SIGTERM: a clean stop (core/stop_signal.h)
  ft::KeepLargeBuffersInHeap();  // rendering's per-frame buffers (core/malloc_policy.h)
  return ft::RunToolBody("generate-dataset", [&] { return Run(argc, argv); });
}
