#include "model/stage_loop.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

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

// Removes the weights and optimizer files of `dir` (named by step, and their temporaries)
// other than `keep`, and those of a state saved before files were named by step.
void RemoveOtherStateFiles(const fs::path& dir, const std::vector<std::string>& keep) {
  static const std::regex kStateFile(R"((weights|optimizer|average)(-[0-9]+)?\.pt(\.tmp\..*)?)");
  std::error_code ec;
  std::vector<fs::path> old;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, kStateFile) &&
        std::find(keep.begin(), keep.end(), name) == keep.end()) {
      old.push_back(entry.path());
    }
  }
  for (const fs::path& p : old) fs::remove(p, ec);
}

double LearningRate(const StageConfig& s, int step) {
  if (step < s.warmup_steps) return s.lr * (step + 1) / s.warmup_steps;
  const double span = std::max(1, s.steps - s.warmup_steps);
  const double p = std::min(1.0, (step - s.warmup_steps) / span);
  const double f = s.lr_final_fraction + (1 - s.lr_final_fraction) * 0.5 * (1 + std::cos(M_PI * p));
  return s.lr * f;
}

// The exponential moving average of a stage's parameters (StageConfig::ema_decay); holds
// nothing when off.
class WeightAverage {
 public:
  WeightAverage(const std::vector<torch::Tensor>& params, double decay)
      : params_(params), decay_(decay) {
    if (!on()) return;
    torch::NoGradGuard no_grad;
    for (const auto& p : params_) average_.push_back(p.detach().clone());
  }
  bool on() const { return decay_ > 0; }
  // after optimiser step `step` (0-based)
  void Update(int step) {
    torch::NoGradGuard no_grad;
    const double d = std::min(decay_, (1.0 + step) / (10.0 + step));
    for (std::size_t i = 0; i < params_.size(); ++i)
      average_[i].mul_(d).add_(params_[i].detach(), 1 - d);
  }
  // Swaps the parameters' values with the average's (twice restores them).
  void Swap() {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < params_.size(); ++i) {
      torch::Tensor weights = params_[i].detach().clone();
      params_[i].detach().copy_(average_[i]);
      average_[i].copy_(weights);
    }
  }
  void Save(const fs::path& file) const {
    torch::serialize::OutputArchive archive;
    for (std::size_t i = 0; i < average_.size(); ++i)
      archive.write("average." + std::to_string(i), average_[i]);
    WriteFileAtomic(file, SerializeArchive(archive, "cannot write " + file.string()));
  }
  void Load(const fs::path& file) {
    const std::string error = "cannot read " + file.string() + " (the weights' moving average)";
    torch::serialize::InputArchive archive;
    std::vector<torch::Tensor> read(average_.size());
    try {
      archive.load_from(file.string());
      for (std::size_t i = 0; i < read.size(); ++i)
        archive.read("average." + std::to_string(i), read[i]);
    } catch (const c10::Error&) {
      throw InputError(error);
    }
    for (std::size_t i = 0; i < read.size(); ++i) {
      if (read[i].sizes() != average_[i].sizes()) throw InputError(error);
      average_[i].copy_(read[i]);
    }
  }

 private:
  std::vector<torch::Tensor> params_;
  double decay_;
  std::vector<torch::Tensor> average_;
};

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
  WeightAverage average(run.params, run.stage.ema_decay);

  // resume from the last checkpoint of this stage
  if (cfg.resume && fs::is_regular_file(state_file)) {
    const Json st = ReadJsonFile(state_file);
    if (st.value("identity", Json()) != Json(identity))
      throw InputError(state_dir.string() +
                       " was made with another config or data; use another --out or --no-resume");
    // the files state.json names (weights.pt and optimizer.pt in a state saved before files
    // were named by step)
    const fs::path weights = state_dir / st.value("weights", std::string("weights.pt"));
    const fs::path optimizer = state_dir / st.value("optimizer", std::string("optimizer.pt"));
    LoadModule(*run.state_module, weights);
    try {
      torch::load(optim, optimizer.string());
    } catch (const c10::Error&) {
      throw InputError("cannot read " + optimizer.string());
    }
    if (average.on()) average.Load(state_dir / st.value("average", std::string()));
    step = st.value("step", 0);
    result.seconds = st.value("seconds", 0.0);
    result.first_loss = st.value("first_loss", 0.0);
    for (const Json& v : st.value("recent", Json::array())) recent.push_back(v.get<double>());
    history = OrderedJson(st.value("history", Json::array()));
    log("[" + run.name + "] resumed at step " + std::to_string(step));
  }

  // The state of step N: weights-N.pt and optimizer-N.pt, then state.json naming them, whose
  // rename commits the state (a run killed before it resumes from the previous state, whose
  // files are still there), then the files of earlier steps go.
  auto save_state = [&]() {
    MakeDirectories(state_dir);
    const std::string weights = "weights-" + std::to_string(step) + ".pt";
    const std::string optimizer = "optimizer-" + std::to_string(step) + ".pt";
    SaveModule(*run.state_module, state_dir / weights);
    torch::serialize::OutputArchive archive;
    optim.save(archive);
    WriteFileAtomic(state_dir / optimizer,
                    SerializeArchive(archive, "cannot write " + (state_dir / optimizer).string()));
    OrderedJson st;
    st["identity"] = identity;
    st["weights"] = weights;
    st["optimizer"] = optimizer;
    std::vector<std::string> files = {weights, optimizer};
    if (average.on()) {
      const std::string file = "average-" + std::to_string(step) + ".pt";
      average.Save(state_dir / file);
      st["average"] = file;
      files.push_back(file);
    }
    st["step"] = step;
    st["seconds"] = result.seconds;
    st["first_loss"] = result.first_loss;
    st["recent"] = std::vector<double>(recent.begin(), recent.end());
    st["history"] = history;
    WriteJsonFile(state_file, st);
    RemoveOtherStateFiles(state_dir, files);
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
    if (run.save) {
      if (average.on()) average.Swap();
      run.save(result);
      if (average.on()) average.Swap();
    }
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
    if (average.on()) average.Update(step);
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
  if (average.on()) average.Swap();  // the caller goes on with the weights it saved
  result.steps = step;
  result.complete = step >= run.stage.steps;
  result.final_loss = mean_recent();
  if (result.first_loss == 0) result.first_loss = result.final_loss;
  return result;
}

}  // namespace ft::model
