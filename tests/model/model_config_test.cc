#include "model/model_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft::model {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ModelConfigTest, JsonRoundTripKeepsEveryField) {
  ModelConfig c;
  c.variant = Variant::kRawFlow;
  c.patch = 4;
  c.denoiser.blocks = 6;
  c.latent_mean = {0.5, 0, 0, 0, 0, 0, 0, 1};
  c.latent_std = {1, 2, 3, 4, 5, 6, 7, 8};
  const OrderedJson j = ToJson(c);
  const ModelConfig back = ModelConfigFromJson(Json::parse(j.dump()), "test");
  EXPECT_EQ(ToJson(back).dump(), j.dump());
  EXPECT_EQ(back.variant, Variant::kRawFlow);
  EXPECT_EQ(back.TokenChannels(), 4 * 4 * 2);
}

// The query grid's offset and stride follow from resolution and grid; a file may state them
// (every checkpoint's does) but only as those values.
TEST(ModelConfigTest, QueryGridIsDerivedAndAStatedOtherOneIsAnError) {
  ModelConfig c;
  c.resolution = 128;
  c.grid = 16;
  c.image_size = 64;
  Json j = Json::parse(ToJson(c).dump());
  EXPECT_EQ(j["grid_offset"], 4.0);
  EXPECT_EQ(j["grid_stride"], 8.0);
  EXPECT_EQ(ModelConfigFromJson(j, "test").Grid().X(15), 124.0);
  j.erase("grid_offset");
  j.erase("grid_stride");
  EXPECT_EQ(ToJson(ModelConfigFromJson(j, "test")).dump(), ToJson(c).dump());
  j["grid_stride"] = 4.0;
  EXPECT_THAT(
      [&] { ModelConfigFromJson(j, "cfg.json"); },
      ThrowsMessage<InputError>(HasSubstr("cfg.json: grid_stride: must be resolution / grid")));
  j["grid_stride"] = 8.0;
  j["grid_offset"] = -1.0;  // no value is taken for "not stated"
  EXPECT_THAT(
      [&] { ModelConfigFromJson(j, "cfg.json"); },
      ThrowsMessage<InputError>(HasSubstr("cfg.json: grid_offset: must be half a grid cell")));
  j.erase("grid_offset");
  j.erase("grid_stride");
  j["grid"] = 24;
  j["patch"] = 8;
  EXPECT_THAT([&] { ModelConfigFromJson(j, "cfg.json"); },
              ThrowsMessage<InputError>(HasSubstr("grid: must divide the resolution")));
}

TEST(ModelConfigTest, SamplerIsEulerOrHeunAndWrittenOnlyWhenNotEuler) {
  ModelConfig c;
  EXPECT_FALSE(Json::parse(ToJson(c).dump()).contains("sampler"));
  c.sampler = "heun";
  Json j = Json::parse(ToJson(c).dump());
  EXPECT_EQ(j["sampler"], "heun");
  EXPECT_EQ(ModelConfigFromJson(j, "test").sampler, "heun");
  j["sampler"] = "rk4";
  EXPECT_THAT(
      [&] { ModelConfigFromJson(j, "cfg.json"); },
      ThrowsMessage<InputError>(HasSubstr("cfg.json: sampler: must be \"euler\" or \"heun\"")));
}

TEST(ModelConfigTest, NoiseScaleIsPositiveAndWrittenOnlyWhenNotOne) {
  ModelConfig c;
  EXPECT_FALSE(Json::parse(ToJson(c).dump()).contains("noise_scale"));
  c.noise_scale = 1.25;
  Json j = Json::parse(ToJson(c).dump());
  EXPECT_EQ(j["noise_scale"], 1.25);
  EXPECT_EQ(ModelConfigFromJson(j, "test").noise_scale, 1.25);
  for (double bad : {0.0, -1.0, 11.0}) {
    j["noise_scale"] = bad;
    EXPECT_THAT([&] { ModelConfigFromJson(j, "cfg.json"); },
                ThrowsMessage<InputError>(HasSubstr("cfg.json: noise_scale: must be in (0, 10]")));
  }
}

TEST(ModelConfigTest, FrameInputDifferenceNeedsTwoFramesAndIsWrittenOnlyWhenSet) {
  ModelConfig c;
  EXPECT_FALSE(Json::parse(ToJson(c).dump()).contains("frame_input"));
  c.cond_frames = 2;
  c.frame_input = "difference";
  Json j = Json::parse(ToJson(c).dump());
  EXPECT_EQ(j["frame_input"], "difference");
  EXPECT_EQ(ModelConfigFromJson(j, "test").frame_input, "difference");
  j["cond_frames"] = 1;
  EXPECT_THAT([&] { ModelConfigFromJson(j, "cfg.json"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "cfg.json: frame_input: \"difference\" needs cond_frames 2 and the CNN")));
  j["cond_frames"] = 2;
  j["frame_input"] = "diff";
  EXPECT_THAT([&] { ModelConfigFromJson(j, "cfg.json"); },
              ThrowsMessage<InputError>(
                  HasSubstr("cfg.json: frame_input: must be \"tokens\" or \"difference\"")));
}

TEST(ModelConfigTest, UnknownKeyIsAnError) {
  Json j = Json::parse(ToJson(ModelConfig{}).dump());
  j["widht"] = 3;
  EXPECT_THAT([&] { ModelConfigFromJson(j, "cfg.json"); },
              ThrowsMessage<InputError>(HasSubstr("widht")));
}

TEST(ModelConfigTest, PatchMustDivideGrid) {
  ModelConfig c;
  c.patch = 5;
  EXPECT_THAT([&] { Validate(c, "cfg"); }, ThrowsMessage<InputError>(HasSubstr("patch")));
}

TEST(ModelConfigTest, GateThresholdMustBeAProbability) {
  for (double bad : {0.0, 1.0, -0.5, 1.5}) {
    ModelConfig c;
    c.motion_gate_threshold = bad;
    EXPECT_THAT([&] { Validate(c, "cfg"); },
                ThrowsMessage<InputError>(HasSubstr("motion_gate_threshold")));
  }
  // checkpoints written before the field existed read as 0.5
  Json j = Json::parse(ToJson(ModelConfig{}).dump());
  j.erase("motion_gate_threshold");
  EXPECT_EQ(ModelConfigFromJson(j, "cfg.json").motion_gate_threshold, 0.5);
}

TEST(ModelConfigTest, VariantNames) {
  for (Variant v : {Variant::kLatentFlow, Variant::kRawFlow, Variant::kRegression})
    EXPECT_EQ(VariantFromName(VariantName(v)), v);
  EXPECT_THAT([] { VariantFromName("diffusion"); },
              ThrowsMessage<InputError>(HasSubstr("forecaster, raw-flow, regression")));
}

}  // namespace
}  // namespace ft::model
