// The method registry: names, specs, errors, roles and ranks, and the hooks each entry's
// resolved method supplies (inputs, cache-key fields, checks).
#include "benchmarks/methods/method_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "benchmarks/methods/oracle_resim.h"
#include "core/config.h"
#include "core/error.h"
#include "tests/benchmarks/methods/method_inputs.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

using testing::Flat;
using ::testing::HasSubstr;
using testing::SmallInput;
using ::testing::ThrowsMessage;

TEST(MethodRegistry, IsSortedAndHoldsTheBuiltInMethods) {
  std::vector<std::string> names;
  for (const auto& e : Methods().entries()) names.push_back(e.name);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_TRUE(Methods().Contains("static"));
  EXPECT_TRUE(Methods().Contains("nearest-neighbour"));
  EXPECT_TRUE(Methods().Contains("external:<name>=<dir>"));
}

TEST(MethodRegistry, UnknownNameListsTheValidOnes) {
  // the list is sorted; the LibTorch methods appear in it when the build has LibTorch
  EXPECT_THAT([] { ResolveMethod("telepathy", {}); },
              ThrowsMessage<InputError>(HasSubstr("unknown forecaster 'telepathy' (valid: "
                                                  "external-tracker:<name>=<dir>, "
                                                  "external:<name>=<dir>, ")));
  try {
    ResolveMethod("telepathy", {});
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.find("nearest-neighbour"), m.find("oracle-resim:bullet"));
    EXPECT_LT(m.find("oracle-resim:bullet"), m.find("static"));
    EXPECT_NE(m.find("static)"), std::string::npos) << m;
  }
}

TEST(MethodRegistry, ExternalSpecMustHaveANameAndAFolder) {
  EXPECT_THAT([] { ResolveMethod("external:nodir", {}); },
              ThrowsMessage<InputError>(HasSubstr("expected external:<name>=<dir>")));
  EXPECT_THAT([] { ResolveMethod("external:bad name=/tmp", {}); },
              ThrowsMessage<InputError>(HasSubstr("expected external:<name>=<dir>")));
  EXPECT_THAT([] { ResolveMethod("external:mine=/nonexistent/preds", {}); },
              ThrowsMessage<InputError>(HasSubstr("'/nonexistent/preds' does not exist")));
}

TEST(MethodRegistry, ResolvesExternalAndStatic) {
  const Image8 im = Flat(100);
  const ForecastInput in = SmallInput(im);
  const ResolvedMethod ext = ResolveMethod("external:mine=/tmp", {});
  EXPECT_EQ(ext.spec, "external:mine=/tmp");
  EXPECT_EQ(ext.name, "external:mine");
  EXPECT_EQ(ext.slug, "external_mine");
  // the cache key holds the predictions file's stamp (null: /tmp/eval-id/00000/tracks.npy is
  // not there)
  EXPECT_EQ(ext.cache_key_fields(in).dump(), R"({"file":null})");
  EXPECT_FALSE(ext.privileged());
  EXPECT_FALSE(ext.is_floor("bullet"));
  EXPECT_THAT([&] { ext.check_input(in); }, ThrowsMessage<InputError>(HasSubstr("missing")));
  const ResolvedMethod st = ResolveMethod("static", {});
  EXPECT_EQ(st.name, "static");
  EXPECT_FALSE(st.privileged());
  EXPECT_FALSE(st.inputs.frame1);
  EXPECT_EQ(st.cache_key_fields(in).dump(), "{}");
  EXPECT_NO_THROW(st.check_input(in));
}

// The embedded default's rows: the baselines, the learned methods, then the privileged ones,
// by each entry's rank; only the privileged role reads the true scene.
TEST(MethodRegistry, DefaultOrderComesFromTheEntriesRanksAndRoles) {
  const std::vector<std::string> names = DefaultMethodNames();
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[0], "static");
  EXPECT_EQ(names[1], "nearest-neighbour");
  int last_rank = -1;
  for (const std::string& name : names) {
    const MethodFactory& f = Methods().Find(name).factory;
    EXPECT_GE(f.rank, last_rank) << name;
    last_rank = f.rank;
    EXPECT_EQ(f.role == MethodRole::kPrivileged, name.rfind("oracle-resim:", 0) == 0) << name;
  }
  EXPECT_EQ(Methods().Find("external-tracker:<name>=<dir>").factory.role, MethodRole::kTracker);
  EXPECT_STREQ(Methods().Find("external:<name>=<dir>").factory.prefix, "external:");
}

TEST(MethodRegistry, OnlyTheTrackerRoleNamesATrackerToo) {
  // every entry with a tracker is of the tracker role, and takes an argument
  for (const auto& e : Methods().entries()) {
    EXPECT_EQ(static_cast<bool>(e.factory.tracker), e.factory.role == MethodRole::kTracker)
        << e.name;
  }
  const test_support::TempDir tmp("method_registry_trackers");
  const std::filesystem::path& dir = tmp.path();
  const std::vector<ResolvedTracker> trackers = TrackersOfMethods(
      {"static", "external:mine=" + dir.string(), "external-tracker:cot=" + dir.string()});
  ASSERT_EQ(trackers.size(), 1u);
  EXPECT_EQ(trackers[0].name, "external-tracker:cot");
  EXPECT_TRUE(trackers[0].external);
  EXPECT_THAT([] { TrackersOfMethods({"external-tracker:cot=/no/such/folder"}); },
              ThrowsMessage<InputError>(HasSubstr("/no/such/folder")));
}

TEST(MethodRegistry, DefaultMethodsNeedNoArgument) {
  for (const std::string& name : DefaultMethodNames()) {
    EXPECT_EQ(Methods().Find(name).factory.prefix, nullptr) << name;
  }
}

TEST(MethodSlug, KeepsFileNameSafeCharacters) {
  EXPECT_EQ(MethodSlug("oracle-resim:bullet"), "oracle-resim_bullet");
  EXPECT_EQ(MethodSlug("a/b c.d_e"), "a_b_c.d_e");
}

// The runner gives the true scene to the methods whose inputs say so: the privileged role's
// alone; an oracle run without it breaks the runner's contract.
TEST(ForecastMethod, TheTrueSceneGoesOnlyToThePrivilegedRole) {
  EXPECT_FALSE(ResolveMethod("static", {}).inputs.scene);
  EXPECT_FALSE(ResolveMethod("external:mine=/tmp", {}).inputs.scene);
#if FT_WITH_BULLET
  EXPECT_TRUE(ResolveMethod("oracle-resim:bullet", {}).inputs.scene);
  const Image8 im = Flat(100);
  const ForecastInput in = SmallInput(im);  // no scene
  OracleResimMethod oracle("bullet");
  EXPECT_THROW(oracle.Predict(in), InternalError);
#endif
}

}  // namespace
}  // namespace ft::benchmarks
