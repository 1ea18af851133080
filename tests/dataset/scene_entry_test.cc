#include "dataset/scene_entry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/json_io.h"

namespace ft::dataset {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// An entry as the generator writes it, its rejections in the simulator's fault order (not
// sorted by name)
const char kEntry[] =
    R"({"index":3,"id":"00003","seed":18446744073709551615,"objects":4,"placement_attempt":2,)"
    R"("rejected_futures":{"non_finite":0,"below_floor":1,"escaped":5},)"
    R"("files":{"image.png":{"sha256":"aa"},"tracks.npy":{"sha256":"bb"}}})";

OrderedJson Parse(const std::string& text) { return ParseOrderedJson(text, "entry.json"); }

TEST(SceneEntryTest, ToJsonOfAParsedEntryGivesBackItsBytes) {
  const SceneEntry e = ParseSceneEntry(Parse(kEntry), "dataset.json", "scenes[0]");
  EXPECT_EQ(e.index, 3);
  EXPECT_EQ(e.id, "00003");
  EXPECT_EQ(e.seed, 18446744073709551615ull);
  EXPECT_EQ(e.objects, 4);
  EXPECT_EQ(e.placement_attempt, 2);
  ASSERT_EQ(e.rejected_futures.size(), 3u);
  EXPECT_EQ(e.rejected_futures[1], (std::pair<std::string, int>{"below_floor", 1}));
  EXPECT_EQ(e.Sha256("tracks.npy"), "bb");
  EXPECT_EQ(e.Sha256("mask.png"), "");
  EXPECT_EQ(ToJson(e).dump(), Parse(kEntry).dump());
  EXPECT_EQ(ToJson(e).dump(2), Parse(kEntry).dump(2));
}

// hand-written manifests (the model tests' synthetic data) leave out the generator's counts
TEST(SceneEntryTest, PlacementAndRejectionsMayBeAbsent) {
  const SceneEntry e = ParseSceneEntry(
      Parse(R"({"index":0,"id":"00000","seed":1,"objects":1,"files":{}})"), "d.json", "s");
  EXPECT_EQ(e.placement_attempt, 0);
  EXPECT_TRUE(e.rejected_futures.empty());
  EXPECT_TRUE(e.sha256.empty());
  EXPECT_EQ(ToJson(e).dump(),
            R"({"index":0,"id":"00000","seed":1,"objects":1,"placement_attempt":0,)"
            R"("rejected_futures":{},"files":{}})");
}

struct BadEntry {
  const char* name;
  const char* json;
  const char* message;  // what the error names after "'dataset.json': "
};

class SceneEntryBadFieldTest : public ::testing::TestWithParam<BadEntry> {};

TEST_P(SceneEntryBadFieldTest, NamesTheFileAndTheField) {
  const OrderedJson j = Parse(GetParam().json);
  EXPECT_THAT(
      [&] { ParseSceneEntry(j, "dataset.json", "splits['train'].scenes[2]"); },
      ThrowsMessage<InputError>(HasSubstr(std::string("'dataset.json': ") + GetParam().message)));
}

INSTANTIATE_TEST_SUITE_P(
    Fields, SceneEntryBadFieldTest,
    ::testing::Values(
        BadEntry{"not_an_object", "[1]", "splits['train'].scenes[2].index must be an integer"},
        BadEntry{"index_negative", R"({"index":-1})",
                 "splits['train'].scenes[2].index = -1 is out of range"},
        BadEntry{"id_of_another_index", R"({"index":2,"id":"00003"})",
                 "splits['train'].scenes[2].id '00003' does not match its index 2"},
        BadEntry{"seed_signed", R"({"index":2,"id":"00002","seed":-4})",
                 "splits['train'].scenes[2].seed must be an unsigned integer"},
        BadEntry{"objects_missing", R"({"index":2,"id":"00002","seed":4})",
                 "splits['train'].scenes[2].objects must be an integer"},
        BadEntry{"placement_a_string",
                 R"({"index":2,"id":"00002","seed":4,"objects":1,"placement_attempt":"1"})",
                 "splits['train'].scenes[2].placement_attempt must be an integer"},
        BadEntry{"rejections_an_array",
                 R"({"index":2,"id":"00002","seed":4,"objects":1,"rejected_futures":[]})",
                 "splits['train'].scenes[2].rejected_futures must be an object"},
        BadEntry{"rejection_count_negative",
                 R"({"index":2,"id":"00002","seed":4,"objects":1,)"
                 R"("rejected_futures":{"escaped":-1}})",
                 "splits['train'].scenes[2].rejected_futures.escaped = -1 is out of range"},
        BadEntry{"files_missing", R"({"index":2,"id":"00002","seed":4,"objects":1})",
                 "splits['train'].scenes[2].files must be an object"},
        BadEntry{"sha256_a_number",
                 R"({"index":2,"id":"00002","seed":4,"objects":1,)"
                 R"("files":{"tracks.npy":{"sha256":7}}})",
                 "splits['train'].scenes[2].files['tracks.npy'].sha256 must be a string"}),
    [](const ::testing::TestParamInfo<BadEntry>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ft::dataset
