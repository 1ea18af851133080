// The trackers of a run: --trackers parsed, the built-in trackers resolved by name in the given
// order, refusals naming the problem, then the external trackers named among the methods.
#include "benchmarks/tracking/tracker_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using Names = std::vector<std::string>;

Names NamesOf(const std::vector<ResolvedTracker>& trackers) {
  Names names;
  for (const ResolvedTracker& t : trackers) names.push_back(t.name);
  return names;
}

TEST(TrackerRegistry, ListsTheBuiltInTrackersSortedByName) {
  EXPECT_EQ(Trackers().NamesJoined(), "dis-flow, static");
  for (const auto& e : Trackers().entries()) {
    const ResolvedTracker t = e.factory();
    EXPECT_EQ(t.name, e.name);
    EXPECT_EQ(t.description, e.description);
    EXPECT_FALSE(t.external) << e.name;
  }
}

TEST(TrackerRegistry, ParsesCommaSeparatedNamesAndNone) {
  EXPECT_EQ(ParseTrackerList("static"), Names{"static"});
  EXPECT_EQ(ParseTrackerList("static,dis-flow"), (Names{"static", "dis-flow"}));
  EXPECT_EQ(ParseTrackerList("dis-flow,static"), (Names{"dis-flow", "static"}));
  EXPECT_EQ(ParseTrackerList("none"), Names{});
  // names are taken as written: no trimming, repeats kept (ResolveTrackers refuses them)
  EXPECT_EQ(ParseTrackerList(" static"), Names{" static"});
  EXPECT_EQ(ParseTrackerList("static,static"), (Names{"static", "static"}));
}

TEST(TrackerRegistry, RefusesEmptyNamesListingTheValidOnes) {
  for (const std::string text : {"", ",", "static,", ",static", "static,,dis-flow"}) {
    EXPECT_THAT(
        [&] { ParseTrackerList(text); },
        ThrowsMessage<InputError>(AllOf(HasSubstr("--trackers"), HasSubstr("got '" + text + "'"),
                                        HasSubstr("valid: dis-flow, static"))))
        << "'" << text << "'";
  }
}

TEST(TrackerRegistry, ResolvesBuiltInsInTheGivenOrder) {
  std::vector<ResolvedTracker> t = ResolveTrackers({"static", "dis-flow"}, {});
  EXPECT_EQ(NamesOf(t), (Names{"static", "dis-flow"}));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_FALSE(t[0].needs_frames);
  EXPECT_TRUE(t[1].needs_frames);
  t = ResolveTrackers({"dis-flow", "static"}, {});
  EXPECT_EQ(NamesOf(t), (Names{"dis-flow", "static"}));
  EXPECT_TRUE(ResolveTrackers({}, {}).empty());
  EXPECT_TRUE(ResolveTrackers(ParseTrackerList("none"), {}).empty());
}

TEST(TrackerRegistry, RefusesUnknownAndRepeatedNamesNamingThem) {
  EXPECT_THAT(
      [] {
        ResolveTrackers({"static", "cotracker"}, {});
      },
      ThrowsMessage<InputError>(AllOf(HasSubstr("--trackers: "),
                                      HasSubstr("unknown tracker 'cotracker'"),
                                      HasSubstr("valid: dis-flow, static"))));
  // as written: a name with a space is not trimmed into a valid one
  EXPECT_THAT([] { ResolveTrackers(ParseTrackerList(" static"), {}); },
              ThrowsMessage<InputError>(HasSubstr("unknown tracker ' static'")));
  EXPECT_THAT(
      [] {
        ResolveTrackers({"static", "dis-flow", "static"}, {});
      },
      ThrowsMessage<InputError>(HasSubstr("--trackers: 'static' is listed twice")));
}

TEST(TrackerRegistry, AddsTheExternalTrackersOfTheMethodSpecsAfterTheBuiltIns) {
  const fs::path dir = test_support::FreshTempDir("ft_tracker_registry");
  const std::vector<ResolvedTracker> t = ResolveTrackers(
      {"dis-flow"}, {"external-tracker:cot=" + dir.string(), "static", "nearest-neighbour",
                     "external:mine=" + dir.string(), "external-tracker:tapir=" + dir.string()});
  // the plain and the external-predictions specs give no tracker
  EXPECT_EQ(NamesOf(t), (Names{"dis-flow", "external-tracker:cot", "external-tracker:tapir"}));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_FALSE(t[0].external);
  EXPECT_TRUE(t[1].external);
  EXPECT_TRUE(t[2].external);
  EXPECT_TRUE(ResolveTrackers({}, {"static", "nearest-neighbour"}).empty());
}

TEST(TrackerRegistry, RefusesAnExternalTrackerWithoutItsFolder) {
  const fs::path missing = test_support::FreshTempDir("ft_tracker_registry") / "missing";
  EXPECT_THAT(
      [&] { ResolveTrackers({"static"}, {"external-tracker:cot=" + missing.string()}); },
      ThrowsMessage<InputError>(AllOf(HasSubstr(missing.string()), HasSubstr("does not exist"))));
}

}  // namespace
}  // namespace ft::benchmarks
