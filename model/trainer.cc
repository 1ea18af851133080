// Train(): checks the config, loads the split once, then runs the requested stages in order
// (model/train_stages.h), each from its own seed.
#include "model/trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "core/version.h"
#include "dataset/data_identity.h"
#include "model/stage_loop.h"
#include "model/track_model.h"
#include "model/train_data.h"
#include "model/train_stages.h"

namespace ft::model {

namespace {

torch::Device ParseDevice(const std::string& name) {
  torch::Device device(torch::kCPU);
  try {
    device = torch::Device(name);
  } catch (const c10::Error&) {
    throw InputError("bad --device '" + name + "'");
  }
  if (device.is_cuda() && !torch::cuda::is_available())
    throw InputError("--device " + name + " but CUDA is not available");
  return device;
}

}  // namespace

std::vector<StageResult> Train(const TrainConfig& cfg_in,
                               const std::function<void(const std::string&)>& sink) {
  TrainConfig cfg = cfg_in;
  // check the config before touching any data
  ValidateTrainConfig(cfg);
  cfg.model.variant = Variant::kLatentFlow;
  const torch::Device device = ParseDevice(cfg.device);
  SetNumThreads(cfg.threads);

  MakeDirectories(cfg.out);
  Logger log(cfg.out / "train.log", sink);
  log("train-forecaster " + std::string(kVersion) + " (" + kGitCommit + "): " + cfg.command);

  // the data, once for every stage
  const auto t_load = std::chrono::steady_clock::now();
  const TrainData data =
      LoadTrainData(cfg.data, cfg.split, cfg.model, cfg.max_scenes, std::max(1, cfg.threads));
  {
    std::ostringstream os;
    os << "loaded " << data.Scenes() << " scenes, " << data.Rows() << " futures of split '"
       << cfg.split << "' from " << cfg.data.string() << " in "
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count()
       << " s; displacement std " << data.displacement_std;
    log(os.str());
  }
  cfg.model.displacement_scale = data.displacement_std;

  StageContext context{cfg, data, device, log, OrderedJson(), {}, {}};
  OrderedJson& record = context.record;
  record["command"] = cfg.command;
  record["git_commit"] = kGitCommit;
  record["version"] = kVersion;
  record["torch"] = TORCH_VERSION;
  record["data"] = {
      {"root", cfg.data.string()},
      {"split", cfg.split},
      {"scenes", data.Scenes()},
      {"futures", data.Rows()},
      {"generator",
       dataset::DataIdentity::OfSplit(dataset::Manifest::Read(cfg.data), cfg.split).ToJson()}};
  record["config"] = ToJson(cfg);

  std::vector<StageResult> results;
  for (const std::string& name : cfg.stages) {
    const TrainStage& stage = FindTrainStage(name);
    torch::manual_seed(DeriveSeed(cfg.seed, HashString("init:" + name)));
    results.push_back(stage.train(stage, context));
    if (!results.back().complete) break;
  }
  return results;
}

}  // namespace ft::model
