// train-forecaster: trains the built-in forecaster (trajectory VAE, then the latent denoiser)
// and its regression / raw-flow variants from a train split (SPEC section 7).
//   train-forecaster --data out/train-data --out out/model --threads 2 --seed 0
//   train-forecaster sample --checkpoint model/checkpoints/forecaster --data out/eval \
//       --split eval-id --k 64 --pred pred.npy [--gt gt.npy --objects objects.npy]
// `sample` writes a checkpoint's samples for every scene of a split as one .npy
// [S, K, T, Gy, Gx, 2] (and optionally the true futures and frame-0 object ids), the input
// of `run-benchmark score`. With --reconstruct it writes instead the VAE's round trip of the
// first K true futures of each scene (forecaster checkpoints only): how much of the futures'
// detail and spread the decoder keeps.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "core/rng.h"
#include "model/track_model.h"
#include "model/trainer.h"

namespace {

struct SampleConfig {
  std::filesystem::path checkpoint, data, pred, gt, objects;
  std::string split = "eval-id";
  int k = 64;
  std::uint64_t seed = 0;
  int threads = 2;
  int max_scenes = 0;
  bool reconstruct = false;
};

int RunSample(const SampleConfig& c) {
  namespace fs = std::filesystem;
  ft::model::SetNumThreads(c.threads);
  const ft::model::TrackModel f = ft::model::TrackModel::Load(c.checkpoint);
  const ft::Json manifest = ft::ReadJsonFile(c.data / "dataset.json");
  if (!manifest.contains("splits") || !manifest["splits"].contains(c.split))
    throw ft::InputError("train-forecaster sample: " + (c.data / "dataset.json").string() +
                         " has no split '" + c.split + "'");
  std::vector<std::string> ids;
  for (const auto& s : manifest["splits"][c.split].value("scenes", ft::Json::array()))
    ids.push_back(s.at("id").get<std::string>());
  if (c.max_scenes > 0 && static_cast<int>(ids.size()) > c.max_scenes) ids.resize(c.max_scenes);
  if (ids.empty()) throw ft::InputError("train-forecaster sample: split '" + c.split + "' is empty");
  std::vector<float> pred, gt;
  std::vector<std::uint8_t> objects;
  std::int64_t k_gt = -1;
  const int t = f.frames(), g = f.grid();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const fs::path dir = c.data / c.split / ids[i];
    const ft::Image8 frame = ft::ReadPng(dir / "image.png");
    f.CheckCompatible(t, g, g, frame.width);
    const auto t0 = std::chrono::steady_clock::now();
    ft::NpyArray a;
    if (!c.gt.empty() || c.reconstruct) {
      a = ft::ReadNpy(dir / "tracks.npy");
      if (a.dtype != ft::DType::kFloat32 || a.shape.size() != 5 || a.shape[1] != t ||
          a.shape[2] != g || a.shape[3] != g || a.shape[4] != 2 || (k_gt >= 0 && a.shape[0] != k_gt))
        throw ft::InputError("train-forecaster sample: " + (dir / "tracks.npy").string() +
                             " does not match the checkpoint or the other scenes");
      if (c.reconstruct && a.shape[0] < c.k)
        throw ft::InputError("train-forecaster sample --reconstruct: " +
                             (dir / "tracks.npy").string() + " has " + std::to_string(a.shape[0]) +
                             " futures, fewer than --k " + std::to_string(c.k));
      k_gt = a.shape[0];
    }
    std::vector<float> s;
    if (c.reconstruct) {
      const std::vector<float> truth(a.Data<float>(), a.Data<float>() + c.k * t * g * g * 2);
      s = f.Reconstruct({frame}, truth, c.k);
    } else {
      s = f.Sample(frame, c.k, ft::DeriveSeed(c.seed, i));
    }
    std::printf("scene %s: %d %s in %.1f s\n", ids[i].c_str(), c.k,
                c.reconstruct ? "reconstructions" : "samples",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    pred.insert(pred.end(), s.begin(), s.end());
    if (!c.gt.empty()) gt.insert(gt.end(), a.Data<float>(), a.Data<float>() + a.NumElements());
    if (!c.objects.empty()) {
      const ft::NpyArray o = ft::ReadNpy(dir / "query_objects.npy");
      if (o.dtype != ft::DType::kUInt8 || o.NumElements() != g * g)
        throw ft::InputError("train-forecaster sample: bad " + (dir / "query_objects.npy").string());
      objects.insert(objects.end(), o.Data<std::uint8_t>(), o.Data<std::uint8_t>() + g * g);
    }
  }
  const std::int64_t n = static_cast<std::int64_t>(ids.size());
  ft::WriteNpy(c.pred, {n, c.k, t, g, g, 2}, pred);
  if (!c.gt.empty()) ft::WriteNpy(c.gt, {n, k_gt, t, g, g, 2}, gt);
  if (!c.objects.empty()) ft::WriteNpy(c.objects, {n, g, g}, objects);
  std::printf("wrote %s [%lld, %d, %d, %d, %d, 2]\n", c.pred.string().c_str(),
              static_cast<long long>(n), c.k, t, g, g);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ft::model::TrainConfig cfg;
  CLI::App app{"train-forecaster: train the built-in forecaster and its variants"};
  std::string config_file;
  std::string stages = "vae,forecaster,regression,raw-flow";
  bool no_resume = false;
  app.add_option("--data", cfg.data, "dataset root (holds dataset.json)");
  app.add_option("--split", cfg.split, "split to train on")->capture_default_str();
  app.add_option("--out", cfg.out, "output folder (checkpoints, state, train.log)");
  app.add_option("--stages", stages, "comma-separated: vae, forecaster, regression, raw-flow")
      ->capture_default_str();
  app.add_option("--config", config_file, "JSON file: model architecture and stage settings");
  app.add_option("--threads", cfg.threads, "LibTorch threads (0: its default)")->capture_default_str();
  app.add_option("--seed", cfg.seed, "seed of every random choice")->capture_default_str();
  app.add_option("--max-scenes", cfg.max_scenes, "use at most this many scenes (0: all)")
      ->capture_default_str();
  app.add_option("--device", cfg.device, "cpu, cuda, cuda:1 ...")->capture_default_str();
  app.add_option("--vae-steps", cfg.vae.steps, "VAE steps")->capture_default_str();
  app.add_option("--forecaster-steps", cfg.forecaster.steps, "latent denoiser steps")
      ->capture_default_str();
  app.add_option("--regression-steps", cfg.regression.steps, "regression steps")
      ->capture_default_str();
  app.add_option("--raw-flow-steps", cfg.raw_flow.steps, "raw-flow steps")->capture_default_str();
  app.add_option("--batch-size", cfg.vae.batch_size, "batch size of every stage")
      ->capture_default_str();
  app.add_option("--checkpoint-every", cfg.checkpoint_every, "steps between checkpoints")
      ->capture_default_str();
  app.add_option("--log-every", cfg.log_every, "steps between log lines")->capture_default_str();
  app.add_flag("--no-resume", no_resume, "start over even if <out>/state exists");
  app.add_option("--stop-after-steps", cfg.stop_after_steps,
                 "stop, checkpointed, after this many steps of this run (0: run to the end)")
      ->capture_default_str();
  SampleConfig sc;
  CLI::App* sample = app.add_subcommand("sample", "write a checkpoint's samples for a split");
  sample->add_option("--checkpoint", sc.checkpoint, "checkpoint folder")->required();
  sample->add_option("--data", sc.data, "dataset root")->required();
  sample->add_option("--split", sc.split, "split")->capture_default_str();
  sample->add_option("--k", sc.k, "samples per scene")->capture_default_str();
  sample->add_option("--seed", sc.seed, "seed (scene i uses DeriveSeed(seed, i))")
      ->capture_default_str();
  sample->add_option("--threads", sc.threads, "LibTorch threads")->capture_default_str();
  sample->add_option("--max-scenes", sc.max_scenes, "at most this many scenes (0: all)");
  sample->add_option("--pred", sc.pred, "output .npy of the samples")->required();
  sample->add_option("--gt", sc.gt, "also write the true futures here");
  sample->add_option("--objects", sc.objects, "also write frame-0 object ids here");
  sample->add_flag("--reconstruct", sc.reconstruct,
                   "write the VAE round trip of the first K true futures instead of samples");
  CLI11_PARSE(app, argc, argv);
  if (sample->parsed()) {
    try {
      return RunSample(sc);
    } catch (const ft::InputError& e) {
      std::cerr << "train-forecaster sample: error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "train-forecaster sample: error: " << e.what() << "\n";
      return 1;
    }
  }
  if (cfg.data.empty() || cfg.out.empty()) {
    std::cerr << "train-forecaster: --data and --out are required\n";
    return 2;
  }

  try {
    for (int i = 0; i < argc; ++i) cfg.command += (i ? " " : "") + std::string(argv[i]);
    cfg.forecaster.batch_size = cfg.regression.batch_size = cfg.raw_flow.batch_size =
        cfg.vae.batch_size;
    if (!config_file.empty())
      ft::model::ReadTrainConfigJson(ft::ReadJsonFile(config_file), config_file, &cfg);
    cfg.resume = !no_resume;
    cfg.stages.clear();
    std::size_t pos = 0;
    while (pos <= stages.size()) {
      const std::size_t comma = std::min(stages.find(',', pos), stages.size());
      if (comma > pos) cfg.stages.push_back(stages.substr(pos, comma - pos));
      pos = comma + 1;
    }
    const auto results = ft::model::Train(cfg, [](const std::string& line) {
      std::cout << line << std::endl;
    });
    for (const auto& r : results)
      std::printf("%-11s %6d steps  loss %.5g -> %.5g  %.0f s%s\n", r.stage.c_str(), r.steps,
                  r.first_loss, r.final_loss, r.seconds, r.complete ? "" : "  (stopped; rerun to resume)");
    return 0;
  } catch (const ft::InputError& e) {
    std::cerr << "train-forecaster: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "train-forecaster: error: " << e.what() << "\n";
    return 1;
  }
}
