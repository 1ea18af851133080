// The training recipe: defaults, its JSON (strict, round trip) and the checks made before any
// data is read.
#include "model/train_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace ft::model {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The keys of ToJson(TrainConfig) that a recipe (--config) may hold.
const std::vector<std::string> kRecipeKeys = {
    "model",          "vae",          "forecaster",       "regression",
    "raw_flow",       "beta",         "huber_delta_px",   "weight_decay",
    "clip_grad_norm", "stats_scenes", "checkpoint_every", "log_every"};

Json RecipeOf(const TrainConfig& c) {
  const Json all = Json::parse(ToJson(c).dump());
  Json recipe = Json::object();
  for (const std::string& k : kRecipeKeys) recipe[k] = all.at(k);
  return recipe;
}

TrainConfig Valid() {
  TrainConfig c;
  c.out = "out";
  return c;
}

TEST(TrainConfigTest, DefaultsRunEveryStageInOrderAndPassValidation) {
  const TrainConfig c;
  EXPECT_EQ(c.stages, (std::vector<std::string>{"vae", "forecaster", "regression", "raw-flow"}));
  EXPECT_EQ(TrainStageNames(), c.stages);
  EXPECT_EQ(c.split, "train");
  EXPECT_EQ(c.beta, 1e-6);
  EXPECT_EQ(c.huber_delta_px, 1.0);
  EXPECT_EQ(c.vae.steps, 3000);
  EXPECT_EQ(c.regression.steps, 1000);
  EXPECT_EQ(c.raw_flow.steps, 2000);
  // the optional stage settings are off
  for (const StageConfig* s : {&c.vae, &c.latent_flow, &c.regression, &c.raw_flow}) {
    EXPECT_EQ(s->ema_decay, 0.0);
    EXPECT_FALSE(s->flip);
    EXPECT_EQ(s->lr_final_fraction, 0.1);
  }
  EXPECT_NO_THROW(ValidateTrainConfig(Valid()));
  // and are not written while off, so older records read the same
  const Json j = Json::parse(ToJson(c).dump());
  for (const char* stage : {"vae", "forecaster", "regression", "raw_flow"}) {
    EXPECT_FALSE(j[stage].contains("ema_decay")) << stage;
    EXPECT_FALSE(j[stage].contains("flip")) << stage;
  }
  // the record's model is the architecture: no variant and no measured statistics
  for (const char* k : {"variant", "displacement_scale", "latent_mean", "latent_std"})
    EXPECT_FALSE(j["model"].contains(k)) << k;
}

TEST(TrainConfigTest, RecipeOfTheRecordReadsBackToTheSameConfig) {
  TrainConfig c;
  c.model.patch = 4;
  c.model.motion_mask_width = 16;
  c.model.denoiser.blocks = 6;
  c.vae = {123, 4, 2e-4, 7, 0.25};
  c.latent_flow.ema_decay = 0.999;
  c.raw_flow.flip = true;
  c.regression.batch_size = 3;
  c.beta = 1e-4;
  c.huber_delta_px = 0.5;
  c.weight_decay = 0.05;
  c.clip_grad_norm = 2.0;
  c.stats_scenes = 64;
  c.checkpoint_every = 10;
  c.log_every = 5;
  const Json recipe = RecipeOf(c);
  EXPECT_EQ(recipe["forecaster"]["ema_decay"], 0.999);
  EXPECT_EQ(recipe["raw_flow"]["flip"], true);

  TrainConfig back;
  ReadTrainConfigJson(recipe, "recipe.json", &back);
  EXPECT_EQ(RecipeOf(back).dump(), recipe.dump());
  EXPECT_EQ(back.model.patch, 4);
  EXPECT_EQ(back.vae.lr_final_fraction, 0.25);
  EXPECT_EQ(back.latent_flow.ema_decay, 0.999);
  EXPECT_TRUE(back.raw_flow.flip);
  EXPECT_FALSE(back.vae.flip);
}

TEST(TrainConfigTest, ARecipeOverridesOnlyWhatItNames) {
  TrainConfig c;
  c.out = "kept";
  c.seed = 9;
  c.vae.batch_size = 5;  // as the --batch-size flag sets it before the recipe is read
  ReadTrainConfigJson(Json::parse(R"({"vae": {"steps": 10}, "log_every": 3})"), "r.json", &c);
  EXPECT_EQ(c.vae.steps, 10);
  EXPECT_EQ(c.vae.batch_size, 5);
  EXPECT_EQ(c.vae.lr, 1e-3);
  EXPECT_EQ(c.latent_flow.steps, 3000);
  EXPECT_EQ(c.log_every, 3);
  EXPECT_EQ(c.checkpoint_every, 250);
  EXPECT_EQ(c.out, "kept");
  EXPECT_EQ(c.seed, 9u);
  // a variant in the model object is ignored: every stage sets its own
  ReadTrainConfigJson(Json::parse(R"({"model": {"variant": "regression", "patch": 4}})"), "r.json",
                      &c);
  EXPECT_EQ(c.model.variant, Variant::kLatentFlow);
  EXPECT_EQ(c.model.patch, 4);
}

TEST(TrainConfigTest, UnknownKeysAndWrongTypesAreInputErrorsNamingTheKey) {
  TrainConfig c;
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse(R"({"bta": 1})"), "r.json", &c); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("r.json: bta: unknown key"),
                                              HasSubstr("beta"), HasSubstr("vae"))));
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse(R"({"vae": {"stpes": 1}})"), "r.json", &c); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("r.json: vae.stpes: unknown key"),
                                              HasSubstr("steps"), HasSubstr("ema_decay"))));
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse(R"({"model": {"widht": 1}})"), "r.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("widht")));
  // the stage's key is raw_flow, its name raw-flow
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse(R"({"raw-flow": {}})"), "r.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("raw-flow: unknown key")));
  EXPECT_THAT(
      [&] { ReadTrainConfigJson(Json::parse(R"({"forecaster": {"steps": "10"}})"), "r.json", &c); },
      ThrowsMessage<InputError>(HasSubstr("forecaster.steps: expected an integer")));
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse("[1]"), "r.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("r.json: expected a JSON object")));
  // an invalid architecture is refused as it is read, naming the field
  EXPECT_THAT([&] { ReadTrainConfigJson(Json::parse(R"({"model": {"patch": 5}})"), "r.json", &c); },
              ThrowsMessage<InputError>(HasSubstr("r.json: model: patch")));
}

struct BadSetting {
  const char* name;
  std::function<void(TrainConfig&)> set;
  const char* message;
};

class InvalidTrainConfigTest : public ::testing::TestWithParam<BadSetting> {};

TEST_P(InvalidTrainConfigTest, IsAnInputErrorNamingTheField) {
  TrainConfig c = Valid();
  GetParam().set(c);
  EXPECT_THAT([&] { ValidateTrainConfig(c); },
              ThrowsMessage<InputError>(HasSubstr(GetParam().message)));
}

INSTANTIATE_TEST_SUITE_P(
    Table, InvalidTrainConfigTest,
    ::testing::Values(
        BadSetting{"NoOut", [](TrainConfig& c) { c.out.clear(); }, "--out is required"},
        BadSetting{"UnknownStage",
                   [](TrainConfig& c) {
                     c.stages = {"vae", "diffusion"};
                   },
                   "unknown stage 'diffusion'"},
        BadSetting{"ZeroSteps", [](TrainConfig& c) { c.vae.steps = 0; }, "vae: steps must be >= 1"},
        BadSetting{"ZeroBatch", [](TrainConfig& c) { c.regression.batch_size = 0; },
                   "regression: batch_size must be >= 1"},
        BadSetting{"ZeroLr", [](TrainConfig& c) { c.latent_flow.lr = 0; },
                   "forecaster: lr must be positive"},
        BadSetting{"NanLr", [](TrainConfig& c) { c.latent_flow.lr = std::nan(""); },
                   "forecaster: lr must be positive"},
        BadSetting{"NegativeWarmup", [](TrainConfig& c) { c.raw_flow.warmup_steps = -1; },
                   "raw-flow: warmup_steps must be >= 0"},
        BadSetting{"NegativeFinalLr", [](TrainConfig& c) { c.vae.lr_final_fraction = -0.1; },
                   "vae: lr_final_fraction must be in [0, 1]"},
        BadSetting{"FinalLrAbovePeak", [](TrainConfig& c) { c.vae.lr_final_fraction = 1.5; },
                   "vae: lr_final_fraction must be in [0, 1]"},
        BadSetting{"EmaDecayOne", [](TrainConfig& c) { c.raw_flow.ema_decay = 1.0; },
                   "raw-flow: ema_decay must be in [0, 1)"},
        BadSetting{"NegativeEmaDecay", [](TrainConfig& c) { c.vae.ema_decay = -0.5; },
                   "vae: ema_decay must be in [0, 1)"},
        BadSetting{"ZeroCheckpointEvery", [](TrainConfig& c) { c.checkpoint_every = 0; },
                   "checkpoint_every and log_every must be >= 1"},
        BadSetting{"ZeroLogEvery", [](TrainConfig& c) { c.log_every = 0; },
                   "checkpoint_every and log_every must be >= 1"},
        BadSetting{"ZeroStatsScenes", [](TrainConfig& c) { c.stats_scenes = 0; },
                   "stats_scenes must be >= 1"},
        BadSetting{"ZeroHuberDelta", [](TrainConfig& c) { c.huber_delta_px = 0; },
                   "huber_delta_px must be positive"},
        BadSetting{"NegativeBeta", [](TrainConfig& c) { c.beta = -1e-6; }, "beta must be >= 0"},
        BadSetting{"NegativeWeightDecay", [](TrainConfig& c) { c.weight_decay = -0.01; },
                   "weight_decay must be >= 0"},
        BadSetting{"ZeroClipNorm", [](TrainConfig& c) { c.clip_grad_norm = 0; },
                   "clip_grad_norm must be positive"},
        BadSetting{"BadModel", [](TrainConfig& c) { c.model.patch = 5; }, "model: patch"}),
    [](const ::testing::TestParamInfo<BadSetting>& info) { return std::string(info.param.name); });

TEST(TrainConfigTest, BoundaryValuesAreAccepted) {
  TrainConfig c = Valid();
  c.vae.warmup_steps = 0;
  c.vae.lr_final_fraction = 0;
  c.latent_flow.lr_final_fraction = 1;
  c.regression.ema_decay = 0.9999;
  c.beta = 0;
  c.weight_decay = 0;
  c.stats_scenes = 1;
  c.checkpoint_every = 1;
  c.log_every = 1;
  c.stages = {"raw-flow"};
  EXPECT_NO_THROW(ValidateTrainConfig(c));
}

}  // namespace
}  // namespace ft::model
