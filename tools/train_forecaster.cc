// train-forecaster: trains the track model (trajectory VAE, then the latent denoiser) and its
// regression / raw-flow variants from a train split (docs/forecaster.md).
//   train-forecaster --data out/train-data --out out/model --threads 2 --seed 0
//   train-forecaster sample --checkpoint model/checkpoints/forecaster --data out/eval \
//       --split eval-id --k 64 --pred pred.npy [--gt gt.npy --objects objects.npy]
// `sample` writes a checkpoint's samples for every scene of a split as one .npy
// [S, K, T, Gy, Gx, 2] (and optionally the true futures and frame-0 object ids), the input
// of `run-benchmark score`. With --reconstruct it writes instead the VAE's round trip of the
// first K true futures of each scene (latent-flow checkpoints only): how much of the futures'
// detail and spread the decoder keeps.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/json_io.h"
#include "core/stop_signal.h"
#include "core/tool_main.h"
#include "core/version.h"
#include "core/writer_lock.h"
#include "dataset/manifest.h"
#include "model/sample_split.h"
#include "model/train_stages.h"
#include "model/trainer.h"
#include "tools/parse_flags.h"

namespace {

constexpr char kTool[] = "train-forecaster";

// "vae,forecaster,..." into stage names (empty items skipped).
std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> items;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    if (comma > pos) items.push_back(list.substr(pos, comma - pos));
    pos = comma + 1;
  }
  return items;
}

// The training run: its flags; the model settings given here win over the --config file's.
struct TrainFlags {
  ft::model::TrainConfig config;
  std::string config_file, stages;
  int batch_size = ft::model::TrainConfig().vae.batch_size;
  bool no_resume = false;
  std::optional<int> cond_frames;
  std::optional<std::string> frame_input;
  std::optional<double> gate_threshold;
};

std::string AllStages() {
  std::string all;
  for (const std::string& name : ft::model::TrainStageNames())
    all += (all.empty() ? "" : ",") + name;
  return all;
}

void AddTrainFlags(CLI::App& app, TrainFlags& f) {
  namespace model = ft::model;
  model::TrainConfig& cfg = f.config;
  f.stages = AllStages();
  app.add_option("--data", cfg.data, "dataset root (holds dataset.json)");
  app.add_option("--split", cfg.split, "split to train on")->capture_default_str();
  app.add_option("--out", cfg.out, "output folder (checkpoints, state, train.log)");
  app.add_option("--stages", f.stages, "comma-separated, of: " + AllStages())
      ->capture_default_str();
  app.add_option("--config", f.config_file, "JSON file: model architecture and stage settings");
  app.add_option("--threads", cfg.threads, "LibTorch threads (0: its default)")
      ->capture_default_str();
  app.add_option("--seed", cfg.seed, "seed of every random choice")->capture_default_str();
  app.add_option("--max-scenes", cfg.max_scenes, "use at most this many scenes (0: all)")
      ->capture_default_str();
  app.add_option("--device", cfg.device, "cpu, cuda, cuda:1 ...")->capture_default_str();
  for (const model::TrainStage& s : model::TrainStages())
    app.add_option("--" + std::string(s.name) + "-steps", (cfg.*s.settings).steps,
                   std::string("steps of ") + s.summary)
        ->capture_default_str();
  app.add_option("--batch-size", f.batch_size, "batch size of every stage")->capture_default_str();
  app.add_option("--checkpoint-every", cfg.checkpoint_every, "steps between checkpoints")
      ->capture_default_str();
  app.add_option("--log-every", cfg.log_every, "steps between log lines")->capture_default_str();
  app.add_option("--cond-frames", f.cond_frames,
                 "frames the denoiser conditions on: 1 (frame 0) or 2 (frames 0 and 1; the split "
                 "must be generated with --frames all); overrides the config's model.cond_frames");
  app.add_option("--frame-input", f.frame_input,
                 "how a 2-frame denoiser sees its frames: tokens (one set per frame) or "
                 "difference (frame 0 and frame 1 minus frame 0 as one image); overrides the "
                 "config's model.frame_input")
      ->check(CLI::IsMember(model::FrameInputs()));
  app.add_option("--motion-gate-threshold", f.gate_threshold,
                 "the motion mask's cut at sampling (p > cut moves), written into the "
                 "checkpoints; overrides the config's model.motion_gate_threshold");
  app.add_flag("--no-resume", f.no_resume, "start over even if <out>/state exists");
  app.add_option("--stop-after-steps", cfg.stop_after_steps,
                 "stop, checkpointed, after this many steps of this run (0: run to the end)")
      ->capture_default_str();
}

void RunTrain(TrainFlags& f, int argc, char** argv) {
  namespace model = ft::model;
  model::TrainConfig& cfg = f.config;
  const ft::dataset::ManifestSnapshot one_state;  // of a dataset extended meanwhile
  if (cfg.data.empty() || cfg.out.empty()) throw ft::InputError("--data and --out are required");
  for (int i = 0; i < argc; ++i) cfg.command += (i ? " " : "") + std::string(argv[i]);
  for (const model::TrainStage& s : model::TrainStages())
    (cfg.*s.settings).batch_size = f.batch_size;
  if (!f.config_file.empty())
    model::ReadTrainConfigJson(ft::ReadJsonFile(f.config_file), f.config_file, &cfg);
  if (f.cond_frames) cfg.model.cond_frames = *f.cond_frames;
  if (f.frame_input) cfg.model.frame_input = *f.frame_input;
  if (f.gate_threshold) cfg.model.motion_gate_threshold = *f.gate_threshold;
  cfg.resume = !f.no_resume;
  cfg.stages = SplitList(f.stages);
  // one training per stage of an --out (core/writer_lock.h): runs of other stages, such as
  // scripts/train.sh's two chains, share the folder
  std::vector<std::unique_ptr<ft::WriterLock>> locks;
  for (const std::string& stage : cfg.stages)
    locks.push_back(std::make_unique<ft::WriterLock>(model::StageStateDir(cfg.out, stage)));
  const auto results =
      model::Train(cfg, [](const std::string& line) { std::cout << line << std::endl; });
  for (const auto& r : results)
    std::printf("%-11s %6d steps  loss %.5g -> %.5g  %.0f s%s\n", r.stage.c_str(), r.steps,
                r.first_loss, r.final_loss, r.seconds,
                r.complete ? "" : "  (stopped; rerun to resume)");
}

// train-forecaster sample: a checkpoint's samples for a split (model/sample_split.h)
CLI::App* AddSampleCommand(CLI::App& app, ft::model::SampleSplitConfig& sc) {
  CLI::App* sample = app.add_subcommand("sample", "write a checkpoint's samples for a split");
  sample->footer(ft::ExitCodeHelp());
  sample->add_option("--checkpoint", sc.checkpoint, "checkpoint folder")->required();
  sample->add_option("--data", sc.data, "dataset root")->required();
  sample->add_option("--split", sc.split, "split")->capture_default_str();
  sample->add_option("--k", sc.k, "samples per scene")->capture_default_str();
  sample
      ->add_option("--seed", sc.seed,
                   "seed (scene s samples with SceneSeed(seed, split, s), as in run-benchmark)")
      ->capture_default_str();
  sample->add_option("--threads", sc.threads, "LibTorch threads")->capture_default_str();
  sample->add_option("--max-scenes", sc.max_scenes, "at most this many scenes (0: all)");
  sample->add_option("--pred", sc.pred, "output .npy of the samples")->required();
  sample->add_option("--gt", sc.gt, "also write the true futures here");
  sample->add_option("--objects", sc.objects, "also write frame-0 object ids here");
  sample->add_flag("--reconstruct", sc.reconstruct,
                   "write the VAE round trip of the first K true futures instead of samples");
  return sample;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"train-forecaster: train the track model and its variants"};
  app.set_version_flag("--version", std::string("futuretracks train-forecaster ") + ft::kVersion);
  app.footer(ft::ExitCodeHelp());
  TrainFlags train;
  AddTrainFlags(app, train);
  ft::model::SampleSplitConfig sc;
  CLI::App* sample = AddSampleCommand(app, sc);
  if (const std::optional<int> exit = ft::tools::ParseFlags(app, argc, argv, kTool)) return *exit;
  if (sample->parsed())
    return ft::RunToolBody(std::string(kTool) + " sample", [&] {
      ft::model::SampleSplit(sc,
                             [](const std::string& line) { std::printf("%s\n", line.c_str()); });
      return ft::kExitSuccess;
    });
  // SIGINT, SIGTERM: the stage saves its state and the run stops cleanly (core/stop_signal.h)
  ft::InstallStopHandlers();
  return ft::RunToolBody(kTool, [&] {
    RunTrain(train, argc, argv);
    return ft::kExitSuccess;
  });
}
