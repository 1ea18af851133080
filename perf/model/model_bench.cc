// Speed of the track model on this machine (docs/forecaster.md: 64 futures of one scene in
// <= 15 s, the training recipe in <= 2 h on 2 cores, a shipped checkpoint loaded in < 1 s).
//   build/perf/model_bench                        the shipped architecture (the recipe.json of
//                                                 core/data_dir.h's SharedDataDir()), 2 threads
//   FT_MODEL_BENCH_CONFIG=cfg.json model_bench    another architecture (a train-forecaster
//                                                 --config file; its "model" is used)
//   FT_MODEL_BENCH_THREADS=1 model_bench
// Counters: params (parameters of the variant's network), gflop (analytic forward FLOPs of
// the measured call), gflop_per_s.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>

#include "core/data_dir.h"
#include "core/json_io.h"
#include "model/network.h"
#include "model/shipped_models.h"
#include "model/track_model.h"
#include "model/train_config.h"

namespace ft::model {
namespace {

ModelConfig BenchConfig(Variant v) {
  // default: the architecture of the shipped checkpoints (their training recipe)
  const char* env = std::getenv("FT_MODEL_BENCH_CONFIG");
  const std::filesystem::path path = env ? env : SharedDataDir() / "recipe.json";
  TrainConfig recipe;
  ReadTrainConfigJson(ReadJsonFile(path), path.string(), &recipe);
  ModelConfig c = recipe.model;
  c.variant = v;
  c.latent_mean.assign(c.latent_channels, 0.0);
  c.latent_std.assign(c.latent_channels, 1.0);
  return c;
}

void SetThreads() {
  const char* t = std::getenv("FT_MODEL_BENCH_THREADS");
  torch::set_num_threads(t ? std::atoi(t) : 2);
}

// Forward FLOPs of one transformer over n samples (matmuls only; 2 per multiply-add).
double TransformerFlops(const TransformerConfig& t, const ModelConfig& c, double n, double img) {
  const double w = t.width, tokens = n * c.Tokens(), cells = c.LatentGrid() * c.LatentGrid();
  double per_block_token = 2 * (3 * w * w + w * w)          // self q, k, v, out
                           + 2 * (w * w + w * w)            // cross q, out
                           + 2 * (2 * t.mlp_ratio * w * w)  // MLP
                           + 2 * 2 * img * w;               // cross scores and values
  double flops = 0;
  for (int b = 0; b < t.blocks; ++b)
    flops += tokens * (per_block_token + 2 * 2 * w * (b % 2 ? c.frames : cells));
  return flops;
}

double ImageTokens(const ModelConfig& c) {
  return static_cast<double>(c.image_tokens) * c.image_tokens * c.cond_frames;
}

void SetCounters(benchmark::State& state, const torch::nn::Module& m, double gflop) {
  state.counters["params"] = static_cast<double>(CountParameters(m));
  state.counters["gflop"] = gflop;
  state.counters["gflop_per_s"] =
      benchmark::Counter(gflop * state.iterations(), benchmark::Counter::kIsRate);
}

// Sampling K = 64 futures of one scene (10 Euler steps + decoding), as TrackModel::Sample.
void BM_Sample64(benchmark::State& state) {
  SetThreads();
  const Variant v = static_cast<Variant>(state.range(0));
  const ModelConfig c = BenchConfig(v);
  torch::manual_seed(0);
  TrackNet net(c, std::filesystem::path());
  net->eval();
  torch::NoGradGuard no_grad;
  const int k = 64;
  torch::Tensor images = torch::rand({1, c.cond_frames, 3, c.image_size, c.image_size}) * 2 - 1;
  torch::Tensor noise =
      torch::randn({k, c.frames, c.LatentGrid() * c.LatentGrid(), c.TokenChannels()});
  for (auto _ : state) benchmark::DoNotOptimize(net->Sample(images, noise));
  const double img = ImageTokens(c);
  double gflop = (v == Variant::kRegression ? 1 : c.sampling_steps) *
                 TransformerFlops(c.denoiser, c, v == Variant::kRegression ? 1 : k, img);
  if (v == Variant::kLatentFlow) gflop += TransformerFlops(c.vae_decoder, c, k, img);
  SetCounters(state, *net, gflop / 1e9);
  state.SetLabel(VariantName(v));
}
BENCHMARK(BM_Sample64)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

// Loading a shipped checkpoint (config.json, the weights' checksum, the tensors), as every
// run of a LibTorch method does once per worker thread; arg: its place in ShippedModels().
void BM_LoadShipped(benchmark::State& state) {
  SetThreads();
  const ShippedModel& m = ShippedModels().at(static_cast<std::size_t>(state.range(0)));
  const std::filesystem::path dir = ShippedCheckpoint(m.name);
  for (auto _ : state) benchmark::DoNotOptimize(TrackModel::Load(dir));
  state.SetLabel(m.name);
}
BENCHMARK(BM_LoadShipped)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(5);

// One training step (forward, backward, AdamW) at batch 16 for the VAE (arg 3) or a
// denoiser variant (args 0..2).
void BM_TrainStep(benchmark::State& state) {
  SetThreads();
  const int which = static_cast<int>(state.range(0));
  const Variant v = which == 3 ? Variant::kLatentFlow : static_cast<Variant>(which);
  const ModelConfig c = BenchConfig(v);
  torch::manual_seed(0);
  TrackNet net(c, std::filesystem::path());
  const int b = 16;
  torch::Tensor images = torch::rand({b, c.cond_frames, 3, c.image_size, c.image_size}) * 2 - 1;
  torch::Tensor u = QueryGrid(c, torch::kCPU).expand({b, c.frames, c.grid, c.grid, 2}) +
                    0.05 * torch::randn({b, c.frames, c.grid, c.grid, 2});
  torch::nn::Module& trained = which == 3 ? static_cast<torch::nn::Module&>(*net->vae)
                                          : static_cast<torch::nn::Module&>(*net->denoiser);
  torch::optim::AdamW opt(trained.parameters(), torch::optim::AdamWOptions(1e-4));
  const torch::Tensor grid = QueryGrid(c, torch::kCPU);
  const double img = ImageTokens(c);
  double gflop = 0;
  for (auto _ : state) {
    opt.zero_grad();
    torch::Tensor loss;
    if (which == 3) {
      auto ctx = net->vae->ImageContext(images);
      auto [mean, logvar] = net->vae->Encode(u, grid, ctx);
      loss = (net->vae->Decode(mean, grid, ctx) - u).abs().mean();
    } else {
      torch::Tensor x1;
      {
        torch::NoGradGuard ng;
        x1 = v == Variant::kLatentFlow
                 ? torch::randn({b, c.frames, c.LatentGrid() * c.LatentGrid(), c.latent_channels})
                 : net->TracksToTokens(u, images, {});
      }
      auto kv = net->denoiser->ImageContext(images);
      loss = (net->denoiser->forward(x1, torch::rand({b}), kv) - x1).pow(2).mean();
    }
    loss.backward();
    opt.step();
  }
  gflop = 3 * (which == 3 ? TransformerFlops(c.vae_encoder, c, b, img) +
                                TransformerFlops(c.vae_decoder, c, b, img)
                          : TransformerFlops(c.denoiser, c, b, img));
  SetCounters(state, trained, gflop / 1e9);
  state.SetLabel(which == 3 ? "vae" : VariantName(v));
}
BENCHMARK(BM_TrainStep)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace ft::model

BENCHMARK_MAIN();
