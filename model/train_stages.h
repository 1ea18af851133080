#pragma once
// The training stages, listed once (docs/forecaster.md): the trajectory VAE, the latent
// denoiser ("forecaster"), and the regression and raw-flow variants. Everything that names,
// configures, validates, seeds, resumes or runs a stage reads this table. Torch-free.
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "model/model_config.h"
#include "model/trainer.h"

namespace ft::model {

struct StageContext;  // model/stage_loop.h

// The name of the stage that trains the trajectory VAE (its state folder holds the VAE the
// latent denoiser builds on).
inline constexpr char kVaeStage[] = "vae";

struct TrainStage {
  // On the command line (--stages, --<name>-steps), in <out>/state/<name>/ and in log lines;
  // every seed of the stage derives from it.
  const char* name;
  const char* key;      // its settings' key in a recipe and in the recorded config
  const char* summary;  // what it trains, for --help
  StageConfig TrainConfig::*settings;
  // The variant whose inference checkpoint <out>/<VariantName> the stage writes; none for
  // the VAE, which only keeps its state.
  std::optional<Variant> variant;
  // Trains or builds on the trajectory VAE: the VAE's settings belong to the stage's identity,
  // and a denoiser stage encodes its targets with the VAE of stage kVaeStage.
  bool uses_vae;
  // Builds the stage's networks, runs its steps (RunStage) and records what it produced.
  StageResult (*train)(const TrainStage& stage, StageContext& context);
};

// The stages in the order of a full run.
const std::vector<TrainStage>& TrainStages();
// The stage called `name`; ft::InputError listing the valid names otherwise.
const TrainStage& FindTrainStage(const std::string& name);

// What must match to resume a stage: everything that changes its result (the data, the seed,
// the architecture, its own settings and, for the stages that use the VAE, the VAE's).
OrderedJson StageIdentity(const TrainConfig& config, const TrainStage& stage);

// The stages' `train` functions: the VAE (model/vae_stage.cc), and the denoiser trained by
// flow matching (latent flow, raw flow) or by regression (model/denoiser_stage.cc).
StageResult TrainVaeStage(const TrainStage& stage, StageContext& context);
StageResult TrainFlowStage(const TrainStage& stage, StageContext& context);
StageResult TrainRegressionStage(const TrainStage& stage, StageContext& context);

}  // namespace ft::model
