// The stage table: names, keys, variants, the refusal of an unknown name, and what a stage's
// identity (what must match to resume it) holds.
#include "model/train_stages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace ft::model {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(TrainStagesTest, TableListsEachStageWithItsKeyVariantAndSettings) {
  const std::vector<TrainStage>& stages = TrainStages();
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(TrainStageNames(),
            (std::vector<std::string>{"vae", "forecaster", "regression", "raw-flow"}));
  const TrainStage& vae = FindTrainStage("vae");
  EXPECT_STREQ(vae.name, kVaeStage);
  EXPECT_FALSE(vae.variant.has_value());  // the VAE writes no inference checkpoint
  EXPECT_TRUE(vae.uses_vae);
  EXPECT_EQ(vae.settings, &TrainConfig::vae);
  const TrainStage& flow = FindTrainStage("forecaster");
  EXPECT_EQ(flow.variant, Variant::kLatentFlow);
  EXPECT_TRUE(flow.uses_vae);
  EXPECT_EQ(flow.settings, &TrainConfig::latent_flow);
  const TrainStage& regression = FindTrainStage("regression");
  EXPECT_EQ(regression.variant, Variant::kRegression);
  EXPECT_FALSE(regression.uses_vae);
  EXPECT_EQ(regression.settings, &TrainConfig::regression);
  const TrainStage& raw = FindTrainStage("raw-flow");
  EXPECT_STREQ(raw.key, "raw_flow");
  EXPECT_EQ(raw.variant, Variant::kRawFlow);
  EXPECT_FALSE(raw.uses_vae);
  EXPECT_EQ(raw.settings, &TrainConfig::raw_flow);
  // a variant's stage is named as its checkpoint folder
  for (const TrainStage& s : stages)
    if (s.variant) EXPECT_STREQ(s.name, VariantName(*s.variant));
}

TEST(TrainStagesTest, AnUnknownNameListsTheValidOnes) {
  for (const char* bad : {"diffusion", "raw_flow", "", "VAE"})
    EXPECT_THAT(
        [&] { FindTrainStage(bad); },
        ThrowsMessage<InputError>(HasSubstr("unknown stage '" + std::string(bad) +
                                            "' (valid: vae, forecaster, regression, raw-flow)")));
}

// A change of one setting of a TrainConfig.
struct Change {
  const char* what;
  std::function<void(TrainConfig&)> apply;
};

bool ChangesIdentity(const Change& change, const char* stage) {
  const TrainConfig base;
  TrainConfig changed = base;
  change.apply(changed);
  const TrainStage& s = FindTrainStage(stage);
  return StageIdentity(base, s).dump() != StageIdentity(changed, s).dump();
}

// What changes every stage's result: the data, the seed, the architecture, the optimiser.
const std::vector<Change> kChangesEveryStage = {
    {"data", [](TrainConfig& c) { c.data = "other-data"; }},
    {"split", [](TrainConfig& c) { c.split = "val"; }},
    {"seed", [](TrainConfig& c) { c.seed = 1; }},
    {"max_scenes", [](TrainConfig& c) { c.max_scenes = 10; }},
    {"model.patch", [](TrainConfig& c) { c.model.patch = 4; }},
    {"model.cnn_width", [](TrainConfig& c) { c.model.cnn_width = 16; }},
    {"model.displacement_scale", [](TrainConfig& c) { c.model.displacement_scale = 0.07; }},
    {"weight_decay", [](TrainConfig& c) { c.weight_decay = 0.1; }},
    {"clip_grad_norm", [](TrainConfig& c) { c.clip_grad_norm = 0.5; }},
};

// What changes no stage's result: where and how the run is driven and logged.
const std::vector<Change> kChangesNoStage = {
    {"out", [](TrainConfig& c) { c.out = "elsewhere"; }},
    {"command", [](TrainConfig& c) { c.command = "train-forecaster --other"; }},
    {"stages", [](TrainConfig& c) { c.stages = {"vae"}; }},
    {"resume", [](TrainConfig& c) { c.resume = false; }},
    {"stop_after_steps", [](TrainConfig& c) { c.stop_after_steps = 5; }},
    {"checkpoint_every", [](TrainConfig& c) { c.checkpoint_every = 7; }},
    {"log_every", [](TrainConfig& c) { c.log_every = 3; }},
};

// The settings of one stage (all of them, the optional ones included).
std::vector<Change> StageSettingChanges(StageConfig TrainConfig::*settings) {
  return {
      {"steps", [=](TrainConfig& c) { (c.*settings).steps += 1; }},
      {"batch_size", [=](TrainConfig& c) { (c.*settings).batch_size += 1; }},
      {"lr", [=](TrainConfig& c) { (c.*settings).lr *= 2; }},
      {"warmup_steps", [=](TrainConfig& c) { (c.*settings).warmup_steps += 1; }},
      {"lr_final_fraction", [=](TrainConfig& c) { (c.*settings).lr_final_fraction = 0.2; }},
      {"ema_decay", [=](TrainConfig& c) { (c.*settings).ema_decay = 0.99; }},
      {"flip", [=](TrainConfig& c) { (c.*settings).flip = true; }},
  };
}

// The VAE's losses and its latent statistics: the VAE's result, and so the latent denoiser's.
const std::vector<Change> kVaeRecipe = {
    {"beta", [](TrainConfig& c) { c.beta = 1e-5; }},
    {"huber_delta_px", [](TrainConfig& c) { c.huber_delta_px = 2.0; }},
    {"stats_scenes", [](TrainConfig& c) { c.stats_scenes = 100; }},
};

TEST(StageIdentityTest, EveryStageDependsOnTheDataSeedArchitectureAndOptimiser) {
  for (const std::string& stage : TrainStageNames()) {
    for (const Change& ch : kChangesEveryStage)
      EXPECT_TRUE(ChangesIdentity(ch, stage.c_str())) << stage << ": " << ch.what;
    for (const Change& ch : kChangesNoStage)
      EXPECT_FALSE(ChangesIdentity(ch, stage.c_str())) << stage << ": " << ch.what;
  }
}

TEST(StageIdentityTest, AStageDependsOnItsOwnSettingsAndNotOnAnotherStages) {
  for (const TrainStage& owner : TrainStages())
    for (const Change& ch : StageSettingChanges(owner.settings))
      for (const TrainStage& s : TrainStages()) {
        // the stages that use the VAE depend on the VAE's settings too
        const bool expected = &s == &owner || (s.uses_vae && owner.settings == &TrainConfig::vae);
        EXPECT_EQ(ChangesIdentity(ch, s.name), expected)
            << "stage " << s.name << ", " << owner.name << "." << ch.what;
      }
}

TEST(StageIdentityTest, TheVaeLossAndStatisticsBelongToTheStagesThatUseTheVae) {
  for (const Change& ch : kVaeRecipe) {
    EXPECT_TRUE(ChangesIdentity(ch, "vae")) << ch.what;
    EXPECT_TRUE(ChangesIdentity(ch, "forecaster")) << ch.what;
    EXPECT_FALSE(ChangesIdentity(ch, "regression")) << ch.what;
    EXPECT_FALSE(ChangesIdentity(ch, "raw-flow")) << ch.what;
  }
  // and the same config gives the same identity, naming its stage
  const TrainConfig c;
  EXPECT_EQ(StageIdentity(c, FindTrainStage("raw-flow")).dump(),
            StageIdentity(TrainConfig(c), FindTrainStage("raw-flow")).dump());
  EXPECT_EQ(StageIdentity(c, FindTrainStage("regression"))["stage"], "regression");
}

}  // namespace
}  // namespace ft::model
