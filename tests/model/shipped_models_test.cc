// The list of shipped checkpoints: one folder per method name, each with the model it must
// hold; an unknown name lists the shipped ones; a model that is not the name's is refused
// naming the folder.
#include "model/shipped_models.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include "core/error.h"

namespace ft::model {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

TEST(ShippedModels, NamesEachMethodsModel) {
  std::vector<std::string> names;
  for (const ShippedModel& m : ShippedModels()) names.push_back(m.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"forecaster", "forecaster-2f", "raw-flow", "regression"}));
  const ShippedModel& two = FindShippedModel("forecaster-2f");
  EXPECT_EQ(two.variant, Variant::kLatentFlow);
  EXPECT_EQ(two.cond_frames, 2);
  for (const char* name : {"forecaster", "raw-flow", "regression"}) {
    // the 1-frame names are their variants' names
    EXPECT_EQ(VariantName(FindShippedModel(name).variant), std::string(name));
    EXPECT_EQ(FindShippedModel(name).cond_frames, 1) << name;
  }
}

TEST(ShippedModels, AnUnknownNameListsTheShippedOnes) {
  EXPECT_THAT([] { FindShippedModel("forecaster-3f"); },
              ThrowsMessage<InputError>(
                  HasSubstr("unknown shipped checkpoint 'forecaster-3f' (valid: forecaster, "
                            "forecaster-2f, raw-flow, regression)")));
  EXPECT_THAT([] { ShippedCheckpoint("forecaster-3f"); },
              ThrowsMessage<InputError>(HasSubstr("'forecaster-3f'")));
}

TEST(ShippedModels, CheckpointFolderIsNamedAfterTheMethod) {
  const char* old = ::getenv("FT_DATA_DIR");
  const std::string saved = old != nullptr ? old : "";
  const std::filesystem::path share = std::filesystem::temp_directory_path();
  ::setenv("FT_DATA_DIR", share.c_str(), 1);
  EXPECT_EQ(ShippedCheckpoint("forecaster-2f"), share / "checkpoints" / "forecaster-2f");
  EXPECT_EQ(ShippedCheckpoint("raw-flow"), share / "checkpoints" / "raw-flow");
  if (old != nullptr) {
    ::setenv("FT_DATA_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("FT_DATA_DIR");
  }
}

TEST(ShippedModels, AnotherModelThanTheNamesIsRefusedNamingTheFolder) {
  ModelConfig c;
  c.variant = Variant::kLatentFlow;
  c.cond_frames = 2;
  EXPECT_NO_THROW(CheckShippedModel(FindShippedModel("forecaster-2f"), c, "ck/forecaster-2f"));
  EXPECT_THAT([&] { CheckShippedModel(FindShippedModel("forecaster"), c, "ck/forecaster"); },
              ThrowsMessage<InputError>(
                  HasSubstr("checkpoint 'ck/forecaster' holds a forecaster model conditioned on "
                            "frames 0 and 1 (cond_frames 2); 'forecaster' needs a forecaster "
                            "model conditioned on frame 0 (cond_frames 1); train one with "
                            "train-forecaster --cond-frames 1")));
  c.variant = Variant::kRawFlow;
  c.cond_frames = 1;
  EXPECT_THAT([&] { CheckShippedModel(FindShippedModel("regression"), c, "ck/regression"); },
              ThrowsMessage<InputError>(AllOf(
                  HasSubstr("checkpoint 'ck/regression' holds a raw-flow model conditioned on "
                            "frame 0 (cond_frames 1); 'regression' needs a regression model"),
                  Not(HasSubstr("train one")))));
}

}  // namespace
}  // namespace ft::model
