// The runner's plan without running a method: the flags it refuses, the splits it scores, the
// methods it resolves, each scene's input, which method runs where, and which predictions are
// cached, this shard's or another shard's.
#include "benchmarks/runner/run_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/query_grid.h"
#include "core/rng.h"
#include "dataset/layout.h"
#include "tests/support/temp_tree.h"

namespace ft::benchmarks {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A scene of T = 3 frames on a 2 x 2 grid, 32 x 32 px, with `futures` true futures.
EvalScene Scene(int index, int futures) {
  EvalScene s;
  s.index = index;
  s.id = dataset::SceneId(index);
  s.spec.seed = 100 + static_cast<std::uint64_t>(index);
  s.spec.camera.width = s.spec.camera.height = 32;
  s.image.width = s.image.height = 32;
  s.image.channels = 3;
  s.image.pixels.assign(32 * 32 * 3, 0);
  s.tracks.shape = {futures, 3, 2, 2, 2};
  s.fingerprint = "scene-" + s.id;
  return s;
}

EvalSplit Split(const std::string& name, int scenes, bool keeps_frame1) {
  EvalSplit split;
  split.name = name;
  split.engine = "bullet";
  split.frames_kept = keeps_frame1 ? "all" : "first";
  split.keeps_frame1 = keeps_frame1;
  for (int i = 0; i < scenes; ++i) {
    split.scenes.push_back(Scene(i, 2));
    if (keeps_frame1) split.scenes.back().frame1 = split.scenes.back().image;
  }
  return split;
}

ResolvedMethod Method(const std::string& name, bool frame1 = false) {
  ResolvedMethod m = NamedMethod(name);
  m.inputs.frame1 = frame1;
  return m;
}

// A dataset.json listing `splits`, each without scenes (enough for the manifest's reader).
fs::path WriteManifest(const fs::path& root, const std::vector<std::string>& splits) {
  OrderedJson s = OrderedJson::object();
  for (const std::string& name : splits) {
    s[name] = {
        {"config", {{"preset", "movi-a"}, {"frames", "first"}, {"futures", 1}, {"grid", 2}}},
        {"preset", {{"timing", {{"frames", 3}}}, {"camera", {{"width", 32}, {"height", 32}}}}},
        {"engine", {{"name", "bullet"}, {"version", "3"}}},
        {"scenes", OrderedJson::array()}};
  }
  const OrderedJson m = {{"format", "futuretracks-dataset"}, {"format_version", 1}, {"splits", s}};
  fs::create_directories(root);
  std::ofstream(dataset::ManifestPath(root)) << m.dump();
  return root;
}

RunConfig Config(const fs::path& out) {
  RunConfig c;
  c.out = out;
  c.samples = 2;
  c.seed = 9;
  return c;
}

TEST(RunPlan, RefusesFlagsNamingThem) {
  const fs::path root = WriteManifest(test_support::FreshTempDir("ft_run_plan"), {"eval-id"});
  RunConfig c = Config(root / "out");
  c.data = root;
  c.methods = {"static"};
  EXPECT_NO_THROW(ValidateRunConfig(c));
  const auto refused = [&](RunConfig bad, const std::string& what) {
    EXPECT_THAT([&] { ValidateRunConfig(bad); }, ThrowsMessage<InputError>(HasSubstr(what)));
  };
  RunConfig bad = c;
  bad.data = root / "missing";
  refused(bad, "--data");
  bad = c;
  bad.shard = Shard{2, 2};
  refused(bad, "--shard");
  bad = c;
  bad.methods.clear();
  refused(bad, "--methods");
  bad = c;
  bad.samples = 0;
  refused(bad, "--samples");
  bad = c;
  bad.fvmd_accel = "fast";
  refused(bad, "--fvmd-accel");
}

TEST(RunPlan, ScoresEverySplitButTheTrainingOneUnlessAsked) {
  const fs::path root =
      WriteManifest(test_support::FreshTempDir("ft_run_plan"), {"eval-id", "eval-ood", "train"});
  const dataset::Manifest manifest = dataset::Manifest::Read(root);
  RunConfig c = Config(root / "out");
  c.data = root;
  EXPECT_EQ(EvalSplitNames(c, manifest), (std::vector<std::string>{"eval-id", "eval-ood"}));
  c.splits = {"eval-ood"};
  EXPECT_EQ(EvalSplitNames(c, manifest), std::vector<std::string>{"eval-ood"});
  c.splits = {"eval-ood", "eval-ood"};
  EXPECT_THAT([&] { EvalSplitNames(c, manifest); },
              ThrowsMessage<InputError>(HasSubstr("'eval-ood' is listed twice")));

  const fs::path only_train = WriteManifest(root / "only-train", {"train"});
  c.data = only_train;
  c.splits.clear();
  EXPECT_THAT([&] { EvalSplitNames(c, dataset::Manifest::Read(only_train)); },
              ThrowsMessage<InputError>(HasSubstr("no evaluation split")));
}

TEST(RunPlan, ResolvesEachMethodOnceAndSkipsOnlyWhenAsked) {
  const fs::path root = WriteManifest(test_support::FreshTempDir("ft_run_plan"), {"eval-id"});
  RunConfig c = Config(root / "out");
  c.data = root;
  c.methods = {"static", "static"};
  std::vector<std::string> skipped;
  EXPECT_THAT([&] { ResolveMethods(c, &skipped); },
              ThrowsMessage<InputError>(HasSubstr("'static' is listed twice")));

  c.methods = {"static", "external:mine=" + (root / "no-such-folder").string()};
  EXPECT_THAT([&] { ResolveMethods(c, &skipped); },
              ThrowsMessage<InputError>(HasSubstr("no-such-folder")));
  c.skip_unavailable = true;
  const std::vector<ResolvedMethod> methods = ResolveMethods(c, &skipped);
  ASSERT_EQ(methods.size(), 1u);
  EXPECT_EQ(methods[0].name, "static");
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_THAT(skipped[0], HasSubstr("external:mine="));

  c.methods = {"external:mine=" + (root / "no-such-folder").string()};
  EXPECT_THAT([&] { ResolveMethods(c, &skipped); },
              ThrowsMessage<InputError>(HasSubstr("no method could be run")));
}

TEST(RunPlan, AnInputCarriesTheScenesSeedAndOnlyWhatTheMethodReads) {
  const EvalSplit split = Split("eval-id", 3, /*keeps_frame1=*/true);
  const RunConfig c = Config("unused");
  const EvalScene& scene = split.scenes[2];
  const ForecastInput plain = MakeInput(split, scene, c, MethodInputs{});
  EXPECT_EQ(plain.split, "eval-id");
  EXPECT_EQ(plain.scene_id, "00002");
  EXPECT_EQ(plain.seed, SceneSeed(9, "eval-id", 2));
  EXPECT_EQ(plain.samples, 2);
  EXPECT_EQ(plain.frames, 3);
  EXPECT_EQ(plain.grid_y, 2);
  EXPECT_EQ(plain.grid_x, 2);
  EXPECT_EQ(plain.query, (QueryGrid{32, 32, 2, 2}.Points()));
  EXPECT_EQ(plain.frame0, &scene.image);
  EXPECT_EQ(plain.frame1, nullptr);
  EXPECT_EQ(plain.scene, nullptr);

  MethodInputs both;
  both.frame1 = both.scene = true;
  const ForecastInput full = MakeInput(split, scene, c, both);
  EXPECT_EQ(full.frame1, &*scene.frame1);
  EXPECT_EQ(full.scene, &scene.spec);
  EXPECT_NE(MakeInput(split, split.scenes[1], c, MethodInputs{}).seed, plain.seed);
}

TEST(RunPlan, AFrameOneMethodRunsOnlyWhereTheSplitKeptIt) {
  const std::vector<EvalSplit> splits = {Split("eval-id", 1, true), Split("eval-ood", 1, false)};
  const NotRun not_run =
      DecideNotRun(splits, {Method("static"), Method("forecaster-2f", /*frame1=*/true)});
  EXPECT_EQ(not_run[0][0], "");
  EXPECT_EQ(not_run[0][1], "");
  EXPECT_EQ(not_run[1][0], "");
  EXPECT_THAT(not_run[1][1], HasSubstr("forecaster-2f: needs frame 1"));
  EXPECT_THAT([&] { DecideNotRun({splits[1]}, {Method("forecaster-2f", true)}); },
              ThrowsMessage<InputError>(HasSubstr("no method can run on the splits asked")));
}

TEST(RunPlan, ChecksEveryInputOfWhatRunsAndCountsThePredictions) {
  const std::vector<EvalSplit> splits = {Split("eval-id", 3, true), Split("eval-ood", 2, false)};
  std::vector<ResolvedMethod> methods = {Method("static"), Method("forecaster-2f", true)};
  std::vector<std::string> checked;
  for (ResolvedMethod& m : methods) {
    m.check_input = [&checked, name = m.name](const ForecastInput& in) {
      checked.push_back(name + " " + in.split + "/" + in.scene_id);
    };
  }
  const NotRun not_run = DecideNotRun(splits, methods);
  // static on 3 + 2 scenes, forecaster-2f on eval-id's 3 only
  EXPECT_EQ(CheckMethodInputs(Config("unused"), splits, methods, not_run), 8u);
  EXPECT_EQ(checked.size(), 8u);
  EXPECT_EQ(std::count(checked.begin(), checked.end(), "forecaster-2f eval-ood/00000"), 0);
  methods[0].check_input = [](const ForecastInput&) { throw InputError("bad file"); };
  EXPECT_THROW(CheckMethodInputs(Config("unused"), splits, methods, not_run), InputError);
}

TEST(RunPlan, ShardsSplitTheUncachedPredictionsInRunOrder) {
  const fs::path out = test_support::FreshTempDir("ft_run_plan");
  const std::vector<EvalSplit> splits = {Split("eval-id", 3, false)};
  const std::vector<ResolvedMethod> methods = {Method("static"), Method("other")};
  const NotRun not_run = DecideNotRun(splits, methods);
  RunConfig c = Config(out);

  // unsharded: all 6 to make, none cached, in (method, scene) order
  std::vector<Todo> todo;
  int others = 0;
  Plan plan = PlanPredictions(c, splits, methods, not_run, &todo, &others);
  ASSERT_EQ(todo.size(), 6u);
  EXPECT_EQ(others, 0);
  EXPECT_EQ(todo[4].method, 1);
  EXPECT_EQ(todo[4].scene, 1);
  ASSERT_EQ(plan[0][1].size(), 3u);

  // one finished prediction is cached for the next plan, and no shard makes it again
  plan[0][0][1].cache.Write(std::vector<float>(2 * 3 * 2 * 2 * 2, 16.0f), 0.5);
  for (int index = 0; index < 2; ++index) {
    c.shard = Shard{index, 2};
    todo.clear();
    others = 0;
    plan = PlanPredictions(c, splits, methods, not_run, &todo, &others);
    EXPECT_TRUE(plan[0][0][1].cached);
    EXPECT_EQ(plan[0][0][1].seconds, 0.5);
    // places 0..5 in run order; place 1 is cached, shard i owns the places g % 2 == i
    const std::vector<int> owned = index == 0 ? std::vector<int>{0, 2, 4} : std::vector<int>{3, 5};
    ASSERT_EQ(todo.size(), owned.size()) << "shard " << index;
    for (std::size_t k = 0; k < owned.size(); ++k) {
      EXPECT_EQ(todo[k].method * 3 + todo[k].scene, owned[k]) << "shard " << index;
    }
    EXPECT_EQ(others, index == 0 ? 2 : 3);
  }

  // another seed is another cache key: nothing cached
  c.shard = Shard{};
  c.seed = 10;
  todo.clear();
  plan = PlanPredictions(c, splits, methods, not_run, &todo, &others);
  EXPECT_FALSE(plan[0][0][1].cached);
  EXPECT_EQ(todo.size(), 6u);
}

}  // namespace
}  // namespace ft::benchmarks
