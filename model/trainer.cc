#include "model/trainer.h"

#include <torch/torch.h>
#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/version.h"
#include "model/motion_mask.h"
#include "model/network.h"
#include "model/train_data.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kStages = {"vae", "forecaster", "regression", "raw-flow"};

// The JSON keys of a stage's settings and of the recipe's plain fields (core/json_reader.h).
const auto kStageFields = [](auto& s, auto&& f) {
  f("steps", s.steps);
  f("batch_size", s.batch_size);
  f("lr", s.lr);
  f("warmup_steps", s.warmup_steps);
  f("lr_final_fraction", s.lr_final_fraction);
};
const auto kRecipeFields = [](auto& c, auto&& f) {
  f("beta", c.beta);
  f("huber_delta_px", c.huber_delta_px);
  f("weight_decay", c.weight_decay);
  f("clip_grad_norm", c.clip_grad_norm);
  f("stats_scenes", c.stats_scenes);
  f("checkpoint_every", c.checkpoint_every);
  f("log_every", c.log_every);
};
// The stages' settings in a recipe: JSON key and member.
template <class Config>  // TrainConfig or const TrainConfig
auto Stages(Config& c) {
  using S = std::remove_reference_t<decltype((c.vae))>;  // const for a const Config
  return std::vector<std::pair<const char*, S*>>{
      {"vae", &c.vae}, {"forecaster", &c.forecaster}, {"regression", &c.regression},
      {"raw_flow", &c.raw_flow}};
}

void ValidateStage(const StageConfig& s, const char* name) {
  const std::string w = std::string("train-forecaster: ") + name + ": ";
  if (s.steps < 1) throw InputError(w + "steps must be >= 1");
  if (s.batch_size < 1) throw InputError(w + "batch_size must be >= 1");
  if (!(s.lr > 0)) throw InputError(w + "lr must be positive");
  if (s.warmup_steps < 0) throw InputError(w + "warmup_steps must be >= 0");
}

// What must match to resume a stage: everything that changes its result (the data, the
// seed, the architecture, its own settings and, for the forecaster, the VAE's).
OrderedJson Identity(const TrainConfig& c, const std::string& stage, double disp_scale) {
  const OrderedJson all = ToJson(c);
  OrderedJson j;
  for (const char* k : {"data", "split", "seed", "max_scenes", "model", "weight_decay",
                        "clip_grad_norm"})
    j[k] = all[k];
  j["stage"] = stage;
  j["settings"] = all[stage == "raw-flow" ? "raw_flow" : stage];
  if (stage == "vae" || stage == "forecaster") {
    j["vae"] = all["vae"];
    j["beta"] = c.beta;
    j["huber_delta_px"] = c.huber_delta_px;
    j["stats_scenes"] = c.stats_scenes;
  }
  j["displacement_scale"] = disp_scale;
  return j;
}

double LearningRate(const StageConfig& s, int step) {
  if (step < s.warmup_steps) return s.lr * (step + 1) / s.warmup_steps;
  const double span = std::max(1, s.steps - s.warmup_steps);
  const double p = std::min(1.0, (step - s.warmup_steps) / span);
  const double f = s.lr_final_fraction + (1 - s.lr_final_fraction) * 0.5 * (1 + std::cos(M_PI * p));
  return s.lr * f;
}

torch::Tensor Randn(at::IntArrayRef shape, std::uint64_t seed, torch::Device device) {
  at::Generator gen = at::detail::createCPUGenerator(seed);
  return torch::randn(shape, gen, torch::kFloat32).to(device);
}

// Logging to the log file and the caller's sink.
class Logger {
 public:
  Logger(const fs::path& file, std::function<void(const std::string&)> sink)
      : out_(file, std::ios::app), sink_(std::move(sink)) {
    if (!out_) throw IoError("train-forecaster: cannot open log file " + file.string());
  }
  void operator()(const std::string& line) {
    out_ << line << '\n';
    out_.flush();
    if (sink_) sink_(line);
  }

 private:
  std::ofstream out_;
  std::function<void(const std::string&)> sink_;
};

// A batch of training rows: normalised tracks [B, T, G, G, 2] and images [B, F, 3, S, S].
struct Batch {
  torch::Tensor u, images;
};

// The images of training rows `rows` as float [N, F, 3, S, S] in [-1, 1] on `device`.
torch::Tensor RowImages(const TrainData& data, const std::vector<int64_t>& rows,
                        torch::Device device) {
  std::vector<int64_t> scenes(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) scenes[i] = data.scene_of[rows[i]];
  return data.images.index_select(0, torch::tensor(scenes)).to(torch::kFloat32).div_(127.5)
      .sub_(1.0).to(device);
}

// Rows i .. i + m - 1.
std::vector<int64_t> RowRange(int64_t i, int64_t m) {
  std::vector<int64_t> rows(m);
  for (int64_t k = 0; k < m; ++k) rows[k] = i + k;
  return rows;
}

Batch MakeBatch(const TrainData& data, int batch, std::uint64_t seed, torch::Device device) {
  Rng rng(seed);
  std::vector<int64_t> rows(batch);
  for (int i = 0; i < batch; ++i) rows[i] = rng.UniformInt(0, data.Rows() - 1);
  Batch b;
  b.u = data.tracks.index_select(0, torch::tensor(rows)).to(device);
  b.images = RowImages(data, rows, device);
  return b;
}

struct StageRun {
  std::string name;
  StageConfig stage;
  std::vector<torch::Tensor> params;    // trained parameters
  torch::nn::Module* state_module;      // saved for resuming
  // loss of one step; `seed` derives every random choice of the step
  std::function<torch::Tensor(int step, std::uint64_t seed)> loss;
  std::function<void(const StageResult&)> save;  // writes the inference checkpoint
};

StageResult RunStage(const TrainConfig& cfg, const StageRun& run, const OrderedJson& identity,
                     Logger& log) {
  const fs::path state_dir = cfg.out / "state" / run.name;
  const fs::path state_file = state_dir / "state.json";
  torch::optim::AdamW optim(run.params, torch::optim::AdamWOptions(run.stage.lr)
                                            .weight_decay(cfg.weight_decay));
  StageResult result;
  result.stage = run.name;
  int step = 0;
  std::deque<double> recent;
  OrderedJson history = OrderedJson::array();

  // resume from the last checkpoint of this stage
  if (cfg.resume && fs::is_regular_file(state_file)) {
    const Json st = ReadJsonFile(state_file);
    if (st.value("identity", Json()).dump() != Json::parse(identity.dump()).dump())
      throw InputError("train-forecaster: " + state_dir.string() +
                       " was made with another config or data; use another --out or --no-resume");
    LoadModule(*run.state_module, state_dir / "weights.pt");
    try {
      torch::load(optim, (state_dir / "optimizer.pt").string());
    } catch (const c10::Error& e) {
      throw InputError("train-forecaster: cannot read " + (state_dir / "optimizer.pt").string());
    }
    step = st.value("step", 0);
    result.seconds = st.value("seconds", 0.0);
    result.first_loss = st.value("first_loss", 0.0);
    for (const Json& v : st.value("recent", Json::array())) recent.push_back(v.get<double>());
    history = OrderedJson::parse(st.value("history", Json::array()).dump());
    log("[" + run.name + "] resumed at step " + std::to_string(step));
  }

  auto save_state = [&]() {
    fs::create_directories(state_dir);
    SaveModule(*run.state_module, state_dir / "weights.pt");
    const fs::path tmp = TemporarySibling(state_dir / "optimizer.pt");
    torch::save(optim, tmp.string());
    fs::rename(tmp, state_dir / "optimizer.pt");
    OrderedJson st;
    st["identity"] = identity;
    st["step"] = step;
    st["seconds"] = result.seconds;
    st["first_loss"] = result.first_loss;
    st["recent"] = std::vector<double>(recent.begin(), recent.end());
    st["history"] = history;
    WriteJsonFile(state_file, st);
  };
  auto mean_recent = [&]() {
    double s = 0;
    for (double v : recent) s += v;
    return recent.empty() ? 0.0 : s / recent.size();
  };

  const std::uint64_t stage_seed = DeriveSeed(cfg.seed, HashString(run.name));
  Progress bar(run.name, run.stage.steps);
  bar.Advance(step);
  auto t_last = std::chrono::steady_clock::now();
  int steps_timed = 0;
  double seconds_timed = 0;
  int steps_this_run = 0;
  while (step < run.stage.steps) {
    if (cfg.stop_after_steps > 0 && steps_this_run >= cfg.stop_after_steps) {
      result.steps = step;
      result.final_loss = mean_recent();
      save_state();
      if (run.save) run.save(result);
      log("[" + run.name + "] stopped at step " + std::to_string(step) + " (--stop-after-steps)");
      break;
    }
    ++steps_this_run;
    const auto t0 = std::chrono::steady_clock::now();
    const double lr = LearningRate(run.stage, step);
    for (auto& group : optim.param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    optim.zero_grad();
    torch::Tensor loss = run.loss(step, DeriveSeed(stage_seed, static_cast<std::uint64_t>(step)));
    const double value = loss.item<double>();
    if (!std::isfinite(value))
      throw InternalError("train-forecaster: " + run.name + ": loss is not finite at step " +
                          std::to_string(step));
    loss.backward();
    torch::nn::utils::clip_grad_norm_(run.params, cfg.clip_grad_norm);
    optim.step();
    ++step;

    const auto t1 = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    result.seconds += dt;
    seconds_timed += dt;
    ++steps_timed;
    recent.push_back(value);
    while (static_cast<int>(recent.size()) > cfg.log_every) recent.pop_front();
    if (step == cfg.log_every) result.first_loss = mean_recent();
    std::ostringstream status;
    status.precision(4);
    status << "loss " << mean_recent();
    bar.SetStatus(status.str());
    bar.Advance();
    if (step % cfg.log_every == 0 || step == run.stage.steps) {
      const double per_step = seconds_timed / std::max(1, steps_timed);
      std::ostringstream os;
      os.precision(5);
      os << "[" << run.name << "] step " << step << "/" << run.stage.steps << " loss "
         << mean_recent() << " lr " << lr << " " << per_step << " s/step eta "
         << FormatDuration(per_step * (run.stage.steps - step));
      log(os.str());
      history.push_back({{"step", step}, {"loss", mean_recent()}});
      steps_timed = 0;
      seconds_timed = 0;
    }
    if (step % cfg.checkpoint_every == 0 || step == run.stage.steps) {
      result.steps = step;
      result.final_loss = mean_recent();
      save_state();
      if (run.save) run.save(result);
    }
    (void)t_last;
  }
  bar.Finish();
  result.steps = step;
  result.complete = step >= run.stage.steps;
  result.final_loss = mean_recent();
  if (result.first_loss == 0) result.first_loss = result.final_loss;
  return result;
}

// How well the motion mask of `net` separates moving from static points on the first
// stats_scenes training rows (a training-set figure, for the log).
std::string MotionMaskReport(ForecasterNet& net, const TrainData& data, const torch::Tensor& qgrid,
                             const TrainConfig& cfg, const std::string& stage) {
  torch::NoGradGuard no_grad;
  net->denoiser->eval();
  const torch::Device device = qgrid.device();
  const int64_t n = std::min<int64_t>(cfg.stats_scenes, data.Rows());
  double right = 0, all = 0, moving = 0, found = 0, predicted = 0;
  for (int64_t i = 0; i < n; i += 32) {
    const int64_t m = std::min<int64_t>(32, n - i);
    torch::Tensor im = RowImages(data, RowRange(i, m), device);
    torch::Tensor truth = MovingPoints(data.tracks.narrow(0, i, m).to(device));
    torch::Tensor pred = (net->denoiser->MotionLogits(im, qgrid) > 0).to(truth.dtype());
    right += (pred == truth).sum().item<double>();
    all += truth.numel();
    moving += truth.sum().item<double>();
    predicted += pred.sum().item<double>();
    found += (pred * truth).sum().item<double>();
  }
  net->denoiser->train();
  std::ostringstream os;
  os.precision(4);
  os << "[" << stage << "] motion mask on " << n << " training futures: " << 100 * right / all
     << " % of points right; moving points found " << 100 * found / std::max(1.0, moving)
     << " %, predicted moving that move " << 100 * found / std::max(1.0, predicted) << " %";
  return os.str();
}

OrderedJson ResultJson(const StageResult& r) {
  return {{"stage", r.stage}, {"steps", r.steps}, {"first_loss", r.first_loss},
          {"final_loss", r.final_loss}, {"seconds", r.seconds}};
}

}  // namespace

OrderedJson ToJson(const TrainConfig& c) {
  OrderedJson j;
  j["data"] = c.data.string();
  j["split"] = c.split;
  j["out"] = c.out.string();
  j["stages"] = c.stages;
  j["threads"] = c.threads;
  j["seed"] = c.seed;
  j["max_scenes"] = c.max_scenes;
  j["device"] = c.device;
  OrderedJson m = ToJson(c.model);
  for (const char* k : {"variant", "displacement_scale", "latent_mean", "latent_std"}) m.erase(k);
  j["model"] = m;
  for (const auto& [key, stage] : Stages(c)) j[key] = FieldsToJson(*stage, kStageFields);
  FieldsToJson(c, kRecipeFields, &j);
  j["resume"] = c.resume;
  j["stop_after_steps"] = c.stop_after_steps;
  j["command"] = c.command;
  return j;
}

void ReadTrainConfigJson(const Json& json, const std::string& where, TrainConfig* c) {
  if (!json.is_object()) throw InputError(where + ": expected a JSON object");
  JsonObjectReader r(json, where);
  if (r.Has("model")) {
    Json m = json["model"];
    m["variant"] = "forecaster";
    c->model = ModelConfigFromJson(m, where + ": model");
    r.Child("model");
  }
  for (const auto& [key, stage] : Stages(*c)) {
    if (!r.Has(key)) continue;
    JsonObjectReader child = r.Child(key);
    ReadFields(child, stage, kStageFields);
    child.Finish();
  }
  ReadFields(r, c, kRecipeFields);
  r.Finish();
}

std::vector<StageResult> Train(const TrainConfig& cfg_in,
                               const std::function<void(const std::string&)>& sink) {
  TrainConfig cfg = cfg_in;
  // check the config before touching any data
  for (const std::string& s : cfg.stages)
    if (std::find(kStages.begin(), kStages.end(), s) == kStages.end())
      throw InputError("train-forecaster: unknown stage '" + s +
                       "' (valid: vae, forecaster, regression, raw-flow)");
  if (cfg.out.empty()) throw InputError("train-forecaster: --out is required");
  ValidateStage(cfg.vae, "vae");
  ValidateStage(cfg.forecaster, "forecaster");
  ValidateStage(cfg.regression, "regression");
  ValidateStage(cfg.raw_flow, "raw-flow");
  if (cfg.checkpoint_every < 1 || cfg.log_every < 1)
    throw InputError("train-forecaster: checkpoint_every and log_every must be >= 1");
  cfg.model.variant = Variant::kForecaster;
  Validate(cfg.model, "train-forecaster: model");
  torch::Device device(torch::kCPU);
  try {
    device = torch::Device(cfg.device);
  } catch (const c10::Error&) {
    throw InputError("train-forecaster: bad --device '" + cfg.device + "'");
  }
  if (device.is_cuda() && !torch::cuda::is_available())
    throw InputError("train-forecaster: --device " + cfg.device + " but CUDA is not available");
  if (cfg.threads > 0) torch::set_num_threads(cfg.threads);

  fs::create_directories(cfg.out);
  Logger log(cfg.out / "train.log", sink);
  log("train-forecaster " + std::string(kVersion) + " (" + kGitCommit + "): " + cfg.command);

  // the data, once for every stage
  const auto t_load = std::chrono::steady_clock::now();
  const TrainData data = LoadTrainData(cfg.data, cfg.split, cfg.model, cfg.max_scenes,
                                       std::max(1, cfg.threads));
  {
    std::ostringstream os;
    os << "loaded " << data.Scenes() << " scenes, " << data.Rows() << " futures of split '"
       << cfg.split << "' from " << cfg.data.string() << " in "
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count()
       << " s; displacement std " << data.displacement_std;
    log(os.str());
  }
  const double disp = data.displacement_std;
  cfg.model.displacement_scale = disp;
  const int64_t g = cfg.model.grid;
  const double px_per_unit = cfg.model.resolution / 2.0;

  OrderedJson record;
  record["command"] = cfg.command;
  record["git_commit"] = kGitCommit;
  record["version"] = kVersion;
  record["torch"] = TORCH_VERSION;
  record["data"] = {{"root", cfg.data.string()}, {"split", cfg.split},
                    {"scenes", data.Scenes()}, {"futures", data.Rows()}};
  record["config"] = ToJson(cfg);
  std::vector<StageResult> results;
  StageResult vae_result;
  bool have_vae_result = false;
  std::vector<double> latent_mean, latent_std;

  for (const std::string& stage : cfg.stages) {
    const std::uint64_t init_seed = DeriveSeed(cfg.seed, HashString("init:" + stage));
    torch::manual_seed(init_seed);
    if (stage == "vae") {
      TrajectoryVae vae(cfg.model, fs::path());
      vae->to(device);
      vae->train();
      ModelConfig mc = cfg.model;
      ForecasterNetImpl grid_maker(mc, fs::path());  // only for the query grid
      const torch::Tensor qgrid = grid_maker.Grid(device);
      const bool gated = cfg.model.motion_mask_width > 0;
      StageRun run;
      run.name = stage;
      run.stage = cfg.vae;
      run.params = vae->parameters();
      run.state_module = vae.get();
      run.loss = [&](int, std::uint64_t seed) {
        Batch b = MakeBatch(data, cfg.vae.batch_size, seed, device);
        auto ctx = vae->ImageContext(b.images);
        auto [mean, logvar] = vae->Encode(b.u, qgrid, ctx);
        torch::Tensor z = mean + torch::exp(0.5 * logvar) * Randn(mean.sizes(), seed ^ 1, device);
        // with a motion mask the decoder only has to produce the moving points' motion: the
        // static points are gated by the truth here, by the mask's prediction when sampling
        torch::Tensor gate;
        if (gated) gate = MovingPoints(b.u).unsqueeze(1).unsqueeze(-1);
        torch::Tensor rec = vae->Decode(z, qgrid, ctx, gate);
        torch::Tensor rec_loss = torch::huber_loss((rec - b.u) * px_per_unit,
                                                   torch::zeros_like(rec), at::Reduction::Mean,
                                                   cfg.huber_delta_px);
        torch::Tensor kl = 0.5 * (mean.pow(2) + torch::exp(logvar) - 1 - logvar).mean();
        return rec_loss + cfg.beta * kl;
      };
      vae_result = RunStage(cfg, run, Identity(cfg, stage, disp), log);
      have_vae_result = true;
      results.push_back(vae_result);
      if (!vae_result.complete) break;
      // latent statistics (per channel, over frames and cells) of posterior means
      torch::NoGradGuard no_grad;
      vae->eval();
      const int64_t n = std::min<int64_t>(cfg.stats_scenes, data.Rows());
      torch::Tensor sum = torch::zeros({cfg.model.latent_channels}, torch::kFloat64);
      torch::Tensor sq = torch::zeros_like(sum);
      int64_t count = 0;
      double mae = 0, moving_err = 0, moving_count = 0;
      for (int64_t i = 0; i < n; i += 32) {
        const int64_t m = std::min<int64_t>(32, n - i);
        torch::Tensor u = data.tracks.narrow(0, i, m).to(device);
        torch::Tensor im = RowImages(data, RowRange(i, m), device);
        auto ctx = vae->ImageContext(im);
        torch::Tensor mean = vae->Encode(u, qgrid, ctx).first;
        torch::Tensor moving = MovingPoints(u);
        torch::Tensor err = (vae->Decode(mean, qgrid, ctx,
                                         gated ? moving.unsqueeze(1).unsqueeze(-1) : torch::Tensor()) -
                             u).abs() * px_per_unit;  // [m, T, G, G, 2]
        mae += err.mean().item<double>() * m;
        moving_err += (err * moving.unsqueeze(1).unsqueeze(-1)).sum().item<double>();
        moving_count += moving.sum().item<double>() * err.size(1) * 2;
        torch::Tensor flat = mean.reshape({-1, mean.size(-1)}).to(torch::kCPU).to(torch::kFloat64);
        sum += flat.sum(0);
        sq += flat.pow(2).sum(0);
        count += flat.size(0);
      }
      torch::Tensor mu = sum / count;
      torch::Tensor sd = (sq / count - mu.pow(2)).clamp_min(1e-12).sqrt().clamp_min(1e-4);
      latent_mean.assign(mu.data_ptr<double>(), mu.data_ptr<double>() + mu.numel());
      latent_std.assign(sd.data_ptr<double>(), sd.data_ptr<double>() + sd.numel());
      std::ostringstream os;
      os << "[vae] reconstruction mean abs error (posterior mean) on " << n
         << " training futures: " << mae / n << " px (moving points: "
         << moving_err / std::max(1.0, moving_count) << " px); latent std:";
      for (double s : latent_std) os << " " << s;
      log(os.str());
      record["vae"] = ResultJson(vae_result);
      record["vae"]["recon_mae_px"] = mae / n;
      record["vae"]["recon_mae_moving_px"] = moving_err / std::max(1.0, moving_count);
      SaveModule(*vae, cfg.out / "state" / "vae" / "vae.pt");
      OrderedJson stats;
      stats["mean"] = latent_mean;
      stats["std"] = latent_std;
      stats["vae"] = record["vae"];
      WriteJsonFile(cfg.out / "state" / "vae" / "latent_stats.json", stats);
      continue;
    }

    // the three generating stages share the denoiser code
    ModelConfig mc = cfg.model;
    mc.variant = stage == "forecaster" ? Variant::kForecaster
                 : stage == "regression" ? Variant::kRegression
                                         : Variant::kRawFlow;
    const StageConfig& sc = stage == "forecaster" ? cfg.forecaster
                            : stage == "regression" ? cfg.regression
                                                    : cfg.raw_flow;
    if (mc.variant == Variant::kForecaster) {
      const fs::path vae_file = cfg.out / "state" / "vae" / "vae.pt";
      if (latent_mean.empty()) {
        // the VAE was trained by an earlier run: its statistics are in its state file
        const fs::path st = cfg.out / "state" / "vae" / "latent_stats.json";
        if (!fs::is_regular_file(st) || !fs::is_regular_file(vae_file))
          throw InputError("train-forecaster: stage 'forecaster' needs a trained VAE in " +
                           (cfg.out / "state" / "vae").string() + " (run stage 'vae' first)");
        const Json j = ReadJsonFile(st);
        latent_mean = j.at("mean").get<std::vector<double>>();
        latent_std = j.at("std").get<std::vector<double>>();
        if (j.contains("vae")) {
          record["vae"] = OrderedJson::parse(j["vae"].dump());
        }
      }
      mc.latent_mean = latent_mean;
      mc.latent_std = latent_std;
    }
    ForecasterNet net(mc, fs::path());
    if (mc.variant == Variant::kForecaster) {
      LoadModule(*net->vae, cfg.out / "state" / "vae" / "vae.pt");
      for (auto& p : net->vae->parameters()) p.set_requires_grad(false);
      net->vae->eval();
    }
    net->to(device);
    net->denoiser->train();
    const int64_t t_frames = mc.frames, cells = mc.LatentGrid() * mc.LatentGrid();
    (void)t_frames;
    (void)cells;
    (void)g;
    const torch::Tensor qgrid = net->Grid(device);
    StageRun run;
    run.name = stage;
    run.stage = sc;
    run.params = net->denoiser->parameters();
    run.state_module = net->denoiser.get();
    run.loss = [&, variant = mc.variant](int, std::uint64_t seed) {
      Batch b = MakeBatch(data, sc.batch_size, seed, device);
      torch::Tensor x1;
      {
        torch::NoGradGuard no_grad;
        torch::Tensor post_noise;
        if (variant == Variant::kForecaster) {
          // a posterior sample, like the VAE's decoder saw in training
          post_noise = Randn({b.u.size(0), mc.frames, mc.LatentGrid() * mc.LatentGrid(),
                              mc.latent_channels}, seed ^ 1, device);
        }
        x1 = net->TracksToTokens(b.u, b.images, post_noise);
      }
      const auto kv = net->denoiser->ImageContext(b.images);
      const int64_t n = x1.size(0);
      // the motion mask learns which points move, next to the denoiser (every variant)
      torch::Tensor mask_loss = torch::zeros({}, x1.options());
      if (mc.motion_mask_width > 0)
        mask_loss = torch::binary_cross_entropy_with_logits(
            net->denoiser->MotionLogits(b.images, qgrid), MovingPoints(b.u));
      if (variant == Variant::kRegression) {
        torch::Tensor pred = net->denoiser->forward(torch::zeros_like(x1),
                                                    torch::zeros({n}, x1.options()), kv);
        return torch::mse_loss(pred, x1) + mask_loss;
      }
      // rectified flow: x_t = (1 - t) x0 + t x1, target velocity x1 - x0, t logit-normal
      torch::Tensor x0 = Randn(x1.sizes(), seed ^ 2, device);
      torch::Tensor t = torch::sigmoid(Randn({n}, seed ^ 3, device));
      torch::Tensor tb = t.view({n, 1, 1, 1});
      torch::Tensor xt = (1 - tb) * x0 + tb * x1;
      return torch::mse_loss(net->denoiser->forward(xt, t, kv), x1 - x0) + mask_loss;
    };
    const std::string variant_name = VariantName(mc.variant);
    run.save = [&](const StageResult& r) {
      OrderedJson rec = record;
      rec["stage"] = ResultJson(r);
      rec["stage"]["complete"] = r.steps >= sc.steps;
      SaveCheckpoint(cfg.out / variant_name, net, rec);
    };
    StageResult r = RunStage(cfg, run, Identity(cfg, stage, disp), log);
    results.push_back(r);
    if (r.complete && mc.motion_mask_width > 0) log(MotionMaskReport(net, data, qgrid, cfg, stage));
    log("[" + stage + "] checkpoint: " + (cfg.out / variant_name).string());
    if (!r.complete) break;
  }
  (void)have_vae_result;
  return results;
}

}  // namespace ft::model
