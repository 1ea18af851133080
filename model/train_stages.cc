#include "model/train_stages.h"

#include "core/error.h"

namespace ft::model {

const std::vector<TrainStage>& TrainStages() {
  static const std::vector<TrainStage> stages = {
      {kVaeStage, "vae", "the trajectory VAE", &TrainConfig::vae, std::nullopt, true,
       &TrainVaeStage},
      {"forecaster", "forecaster", "the latent denoiser (flow matching in the VAE's latent space)",
       &TrainConfig::latent_flow, Variant::kLatentFlow, true, &TrainFlowStage},
      {"regression", "regression", "the regression variant (one deterministic prediction)",
       &TrainConfig::regression, Variant::kRegression, false, &TrainRegressionStage},
      {"raw-flow", "raw_flow", "the raw-flow variant (flow matching on raw displacements)",
       &TrainConfig::raw_flow, Variant::kRawFlow, false, &TrainFlowStage},
  };
  return stages;
}

std::vector<std::string> TrainStageNames() {
  std::vector<std::string> names;
  for (const TrainStage& s : TrainStages()) names.push_back(s.name);
  return names;
}

const TrainStage& FindTrainStage(const std::string& name) {
  std::string valid;
  for (const TrainStage& s : TrainStages()) {
    if (s.name == name) return s;
    valid += (valid.empty() ? "" : ", ") + std::string(s.name);
  }
  throw InputError("unknown stage '" + name + "' (valid: " + valid + ")");
}

OrderedJson StageIdentity(const TrainConfig& c, const TrainStage& stage) {
  const OrderedJson all = ToJson(c);
  OrderedJson j;
  for (const char* k :
       {"data", "split", "seed", "max_scenes", "model", "weight_decay", "clip_grad_norm"})
    j[k] = all[k];
  j["stage"] = stage.name;
  j["settings"] = all[stage.key];
  if (stage.uses_vae) {
    j["vae"] = all[FindTrainStage(kVaeStage).key];
    j["beta"] = c.beta;
    j["huber_delta_px"] = c.huber_delta_px;
    j["stats_scenes"] = c.stats_scenes;
  }
  j["displacement_scale"] = c.model.displacement_scale;
  return j;
}

}  // namespace ft::model
