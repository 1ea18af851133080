// A split's data identity: read from a checkpoint's training record (the recorded form and the
// older one that holds only the training tool's version), written back, and compared with the
// evaluated split's: each difference named, the preset never, an older record by version only.
#include "dataset/data_identity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace ft::dataset {
namespace {

using ::testing::ElementsAre;

DataIdentity Current() {
  DataIdentity id;
  id.generator_version = "0.3.0";
  id.preset = "movi-a";
  id.engine = "bullet";
  id.resolution = 256;
  id.grid = 32;
  id.frames = 24;
  return id;
}

TEST(DataIdentity, RoundTripsThroughTheTrainingRecord) {
  const Json training = {
      {"version", "0.3.0"},
      {"data", {{"root", "d"}, {"generator", Json::parse(Current().ToJson().dump())}}}};
  const DataIdentity id = DataIdentity::FromTrainingRecord(training, "config.json");
  EXPECT_TRUE(id.recorded);
  EXPECT_EQ(id.generator_version, "0.3.0");
  EXPECT_EQ(id.engine, "bullet");
  EXPECT_EQ(id.grid, 32);
  EXPECT_TRUE(TrainingDataDifferences(id, Current()).empty());
}

TEST(DataIdentity, AnOlderRecordGivesTheToolsVersionAndIsComparedByItAlone) {
  const DataIdentity old =
      DataIdentity::FromTrainingRecord({{"version", "0.1.0"}, {"data", {{"root", "d"}}}}, "c");
  EXPECT_FALSE(old.recorded);
  EXPECT_EQ(old.generator_version, "0.1.0");
  EXPECT_THAT(TrainingDataDifferences(old, Current()),
              ElementsAre("generator 0.1.0, evaluated on 0.3.0"));
  EXPECT_THROW(DataIdentity::FromTrainingRecord(Json::object(), "c"), InputError);
}

TEST(DataIdentity, NamesEachDifferenceButThePreset) {
  DataIdentity trained = Current();
  trained.generator_version = "0.2.0";
  trained.engine = "ode";
  trained.frames = 32;
  trained.preset = "movi-a-ood";  // an out-of-distribution split differs by design
  EXPECT_THAT(TrainingDataDifferences(trained, Current()),
              ElementsAre("generator 0.2.0, evaluated on 0.3.0", "engine ode, evaluated on bullet",
                          "frames 32, evaluated on 24"));
}

}  // namespace
}  // namespace ft::dataset
