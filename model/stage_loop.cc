#include "model/stage_loop.h"

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/stop_signal.h"
#include "model/network.h"
#include "model/trainer.h"

namespace ft::model {

namespace fs = std::filesystem;

namespace {

double LearningRate(const StageConfig& s, int step) {
  if (step < s.warmup_steps) return s.lr * (step + 1) / s.warmup_steps;
  const double span = std::max(1, s.steps - s.warmup_steps);
  const double p = std::min(1.0, (step - s.warmup_steps) / span);
  const double f = s.lr_final_fraction + (1 - s.lr_final_fraction) * 0.5 * (1 + std::cos(M_PI * p));
  return s.lr * f;
}

}  // namespace

Logger::Logger(const fs::path& file, std::function<void(const std::string&)> sink)
    : out_(file, std::ios::app), sink_(std::move(sink)) {
  if (!out_) throw IoError("cannot open log file " + file.string());
}

void Logger::operator()(const std::string& line) {
  out_ << line << '\n';
  out_.flush();
  if (sink_) sink_(line);
}

fs::path StateDir(const TrainConfig& config, const std::string& stage) {
  return StageStateDir(config.out, stage);
}

fs::path StageStateDir(const fs::path& out, const std::string& stage) {
  return out / "state" / stage;
}

void MakeDirectories(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create " + dir.string() + ": " + ec.message());
}

OrderedJson ToJson(const StageResult& r) {
  return {{"stage", r.stage},
          {"steps", r.steps},
          {"first_loss", r.first_loss},
          {"final_loss", r.final_loss},
          {"seconds", r.seconds}};
}

torch::Tensor Randn(at::IntArrayRef shape, std::uint64_t seed, torch::Device device) {
  at::Generator gen = at::detail::createCPUGenerator(seed);
  return torch::randn(shape, gen, torch::kFloat32).to(device);
}

StageResult RunStage(const TrainConfig& cfg, const StageRun& run, const OrderedJson& identity,
                     Logger& log) {
  const fs::path state_dir = StateDir(cfg, run.name);
  const fs::path state_file = state_dir / "state.json";
  torch::optim::AdamW optim(
      run.params, torch::optim::AdamWOptions(run.stage.lr).weight_decay(cfg.weight_decay));
  StageResult result;
  result.stage = run.name;
  int step = 0;
  std::deque<double> recent;
  OrderedJson history = OrderedJson::array();

  // resume from the last checkpoint of this stage
  if (cfg.resume && fs::is_regular_file(state_file)) {
    const Json st = ReadJsonFile(state_file);
    if (st.value("identity", Json()) != Json(identity))
      throw InputError(state_dir.string() +
                       " was made with another config or data; use another --out or --no-resume");
    LoadModule(*run.state_module, state_dir / "weights.pt");
    try {
      torch::load(optim, (state_dir / "optimizer.pt").string());
    } catch (const c10::Error&) {
      throw InputError("cannot read " + (state_dir / "optimizer.pt").string());
    }
    step = st.value("step", 0);
    result.seconds = st.value("seconds", 0.0);
    result.first_loss = st.value("first_loss", 0.0);
    for (const Json& v : st.value("recent", Json::array())) recent.push_back(v.get<double>());
    history = OrderedJson(st.value("history", Json::array()));
    log("[" + run.name + "] resumed at step " + std::to_string(step));
  }

  auto save_state = [&]() {
    MakeDirectories(state_dir);
    SaveModule(*run.state_module, state_dir / "weights.pt");
    const fs::path optimizer = state_dir / "optimizer.pt";
    const fs::path tmp = TemporarySibling(optimizer);
    std::error_code ec;
    try {
      torch::save(optim, tmp.string());
    } catch (const c10::Error& e) {
      fs::remove(tmp, ec);
      throw IoError("cannot write " + optimizer.string() + ": " + e.what_without_backtrace());
    }
    fs::rename(tmp, optimizer, ec);
    if (ec) throw IoError("cannot rename " + tmp.string() + ": " + ec.message());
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
  // a checkpoint: the resumable state and, when the stage has one, the inference checkpoint
  auto checkpoint = [&]() {
    result.steps = step;
    result.final_loss = mean_recent();
    save_state();
    if (run.save) run.save(result);
  };

  const std::uint64_t stage_seed = DeriveSeed(cfg.seed, HashString(run.name));
  Progress bar(run.name, run.stage.steps);
  bar.Advance(step);
  int steps_timed = 0;
  double seconds_timed = 0;
  int steps_this_run = 0;
  while (step < run.stage.steps) {
    // SIGTERM / SIGINT (a scheduler's preemption, Ctrl-C): save where the run is, then stop;
    // the same command resumes from here (core/stop_signal.h)
    if (StopSignal() != 0) {
      checkpoint();
      log("[" + run.name + "] stopped at step " + std::to_string(step) +
          " by a signal, state saved");
      throw Interrupted(StopSignal());
    }
    if (cfg.stop_after_steps > 0 && steps_this_run >= cfg.stop_after_steps) {
      checkpoint();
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
      throw InternalError(run.name + ": loss is not finite at step " + std::to_string(step));
    loss.backward();
    torch::nn::utils::clip_grad_norm_(run.params, cfg.clip_grad_norm);
    optim.step();
    ++step;

    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
    if (step % cfg.checkpoint_every == 0 || step == run.stage.steps) checkpoint();
  }
  bar.Finish();
  result.steps = step;
  result.complete = step >= run.stage.steps;
  result.final_loss = mean_recent();
  if (result.first_loss == 0) result.first_loss = result.final_loss;
  return result;
}

}  // namespace ft::model
