// A split's data identity: read from a checkpoint's training record (the recorded form and the
// older one that holds only the training tool's version), written back, and compared with the
// evaluated split's: each difference named, the preset never, an older record by version only.
// Read from a checkpoint folder's config.json: its format checked, errors naming the file.
#include "dataset/data_identity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft::dataset {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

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

TEST(DataIdentity, OfACheckpointFolderReadsItsConfigJson) {
  test_support::TempDir dir("identity_checkpoint");
  const std::filesystem::path config = dir.path() / "config.json";
  OrderedJson j = {
      {"format", kCheckpointFormat},
      {"format_version", kCheckpointFormatVersion},
      {"model", OrderedJson::object()},
      {"training", {{"version", "0.3.0"}, {"data", {{"generator", Current().ToJson()}}}}}};
  WriteFileAtomic(config, j.dump());
  const DataIdentity id = DataIdentity::OfCheckpoint(dir.path());
  EXPECT_TRUE(id.recorded);
  EXPECT_EQ(id.ToJson(), Current().ToJson());

  j["training"] = {{"version", "0.1.0"}};  // a record from before the identity
  WriteFileAtomic(config, j.dump());
  EXPECT_FALSE(DataIdentity::OfCheckpoint(dir.path()).recorded);
  EXPECT_EQ(DataIdentity::OfCheckpoint(dir.path()).generator_version, "0.1.0");

  const std::string file = "'" + config.string() + "'";
  const auto fails = [&](const OrderedJson& bad, const std::string& message) {
    WriteFileAtomic(config, bad.dump());
    EXPECT_THAT([&] { DataIdentity::OfCheckpoint(dir.path()); },
                ThrowsMessage<InputError>(HasSubstr(file + ": " + message)))
        << bad.dump();
  };
  OrderedJson other = j;
  other["format"] = "futuretracks-dataset";
  fails(other, "not a 'futuretracks-forecaster' file");
  fails(OrderedJson::array(), "not a 'futuretracks-forecaster' file");
  other = j;
  other["format_version"] = kCheckpointFormatVersion + 1;
  fails(other, "unsupported format_version (this build reads 1)");
  other = j;
  other.erase("training");
  fails(other, "training.data.generator must hold");
  other["training"] = {{"data", {{"generator", {{"version", "0.3.0"}}}}}};
  fails(other, "training.data.generator must hold");
  std::filesystem::remove(config);
  EXPECT_THAT(
      [&] { DataIdentity::OfCheckpoint(dir.path()); },
      ThrowsMessage<InputError>(HasSubstr("'" + dir.path().string() + "': no config.json")));
}

}  // namespace
}  // namespace ft::dataset
