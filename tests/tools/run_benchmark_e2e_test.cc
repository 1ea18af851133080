// run-benchmark end to end, as a user runs it: a tiny dataset made with generate-dataset,
// every registered method, the four leaderboard files, the cache, and strict validation of
// external predictions (exit code 2, a message naming the file and the expected shape, and
// no leaderboard left behind).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace {

namespace fs = std::filesystem;
using ::ft::benchmarks::testing::FreshTempDir;
using ::ft::benchmarks::testing::MakeTinyDataset;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::ft::test_support::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kScenes = 2;
constexpr int kFutures = 6;  // = --samples, so the ground truth itself is a valid prediction
const char* const kSceneIds[] = {"00000", "00001"};

// The dataset, made once per test process and removed when the process ends.
const fs::path& Data() {
  static const TempDir dir("bench_e2e");
  static const bool made = [] {
    const std::string error = MakeTinyDataset(dir.path(), kScenes, kFutures, 6);
    if (!error.empty()) ADD_FAILURE() << "generate-dataset failed:\n" << error;
    return true;
  }();
  (void)made;
  return dir.path();
}

// Copies the ground truth of every eval scene into <dir>/eval-id/<scene>/tracks.npy.
void WriteGroundTruthPredictions(const fs::path& dir) {
  for (const char* id : kSceneIds) {
    fs::create_directories(dir / "eval-id" / id);
    fs::copy_file(Data() / "eval-id" / id / "tracks.npy", dir / "eval-id" / id / "tracks.npy",
                  fs::copy_options::overwrite_existing);
  }
}

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// leaderboard.json's entry for `method` in split 0.
const ft::Json& MethodEntry(const ft::Json& board, const std::string& method) {
  for (const auto& m : board.at("splits").at(0).at("methods")) {
    if (m.at("method") == method) return m;
  }
  static const ft::Json none;
  ADD_FAILURE() << "no method " << method << " in leaderboard.json";
  return none;
}

double Metric(const ft::Json& board, const std::string& method, const char* key) {
  const ft::Json& v = MethodEntry(board, method).at("metrics").at(key);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

// One full run with every registered method, shared by the tests that read its files.
class FullRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir("bench_full");
    WriteGroundTruthPredictions(root_->path() / "gt-preds");
    args_ = new std::string("--data " + Q(Data()) +
                            " --methods static,nearest-neighbour,oracle-resim:bullet,"
                            "oracle-resim:ode,external:truth=" +
                            (root_->path() / "gt-preds").string() + " --samples " +
                            std::to_string(kFutures) + " --splits eval-id --threads 2 --out " +
                            Q(root_->path() / "report"));
    first_ = new ToolResult(RunTool("run-benchmark", *args_));
  }
  static void TearDownTestSuite() {
    delete root_;
    delete args_;
    delete first_;
  }
  void SetUp() override { ASSERT_EQ(first_->code, 0) << first_->output; }

  static fs::path Report(const char* file) { return root_->path() / "report" / file; }
  static ft::Json Board() { return ft::ReadJsonFile(Report("leaderboard.json")); }

  static TempDir* root_;
  static std::string* args_;
  static ToolResult* first_;
};
TempDir* FullRunTest::root_ = nullptr;
std::string* FullRunTest::args_ = nullptr;
ToolResult* FullRunTest::first_ = nullptr;

const std::vector<std::string> kMethods = {"static", "nearest-neighbour", "oracle-resim:bullet",
                                           "oracle-resim:ode", "external:truth"};

TEST_F(FullRunTest, WritesAllFourFilesAndTheyParse) {
  // markdown: one table row per method, privileged rows marked, the floor named
  const std::string md = ft::ReadFile(Report("leaderboard.md"));
  EXPECT_THAT(md,
              HasSubstr("| Method | FVMD ↓ | FVMD(S) ↓ | Best-of-K ↓ | Energy dist. ↓ | LRTL ↓ |"));
  for (const auto& m : kMethods) EXPECT_THAT(md, HasSubstr("| " + m)) << m;
  EXPECT_THAT(md, HasSubstr("| oracle-resim:bullet † (floor) |"));
  EXPECT_THAT(md, HasSubstr("| oracle-resim:ode † |"));

  // csv: the exact header, one numeric row per method, each per-scene metric with its interval
  const std::vector<std::string> csv = Lines(ft::ReadFile(Report("leaderboard.csv")));
  ASSERT_EQ(csv.size(), 1 + kMethods.size());
  EXPECT_EQ(csv[0],
            "split,method,fvmd,fvmd_s,fvmd_s_lo,fvmd_s_hi,best_of_k,best_of_k_lo,best_of_k_hi,"
            "mse_min,mse_min_lo,mse_min_hi,mse_mean,mse_mean_lo,mse_mean_hi,mse_meant,"
            "mse_meant_lo,mse_meant_hi,lrtl,lrtl_lo,lrtl_hi,kappa,kappa_lo,kappa_hi,kappa_gt,"
            "kappa_gt_lo,kappa_gt_hi,energy_distance,energy_distance_lo,energy_distance_hi,"
            "data_differences");
  for (std::size_t i = 1; i < csv.size(); ++i) {
    std::vector<std::string> cells;
    std::istringstream row(csv[i]);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (csv[i].back() == ',') cells.push_back("");  // no data differences: an empty last cell
    ASSERT_EQ(cells.size(), 31u) << csv[i];
    EXPECT_EQ(cells.back(), "") << csv[i];
    cells.pop_back();
    EXPECT_EQ(cells[0], "eval-id");
    EXPECT_EQ(cells[1], kMethods[i - 1]);
    for (std::size_t c = 2; c < cells.size(); ++c) {
      EXPECT_TRUE(std::isfinite(std::stod(cells[c]))) << csv[i];
    }
  }

  // json: config, provenance, per-scene results
  const ft::Json board = Board();
  EXPECT_EQ(board.at("config").at("samples"), kFutures);
  EXPECT_FALSE(board.at("versions").at("git_commit").get<std::string>().empty());
  EXPECT_TRUE(board.at("versions").at("engines").contains("bullet"));
  ASSERT_EQ(board.at("splits").size(), 1u);
  EXPECT_EQ(board["splits"][0]["engine"], "bullet");
  for (const auto& m : kMethods) {
    const ft::Json& e = MethodEntry(board, m);
    EXPECT_EQ(e.at("scenes").size(), static_cast<std::size_t>(kScenes)) << m;
    EXPECT_EQ(e.at("privileged").get<bool>(), m.rfind("oracle", 0) == 0) << m;
    EXPECT_TRUE(e.at("timings").contains("predict_seconds"));
    // every per-scene metric has its interval; every method but a column's best is compared
    for (const char* key : {"fvmd_s", "best_of_k", "energy_distance", "kappa"}) {
      const ft::Json& ci = e.at("intervals").at(key);
      EXPECT_LE(ci[0].get<double>(), ci[1].get<double>()) << m << " " << key;
      const ft::Json& cmp = e.at("comparisons").at(key);
      EXPECT_TRUE(cmp.contains("best") || cmp.contains("resolved")) << m << " " << key;
    }
  }
  EXPECT_EQ(board.at("statistics").at("resamples"), 1000);
  EXPECT_EQ(board.at("config").at("clip_margin"), 1.0);
  EXPECT_TRUE(MethodEntry(board, "oracle-resim:bullet").at("floor").get<bool>());
  EXPECT_FALSE(MethodEntry(board, "oracle-resim:ode").at("floor").get<bool>());

  // html: self-contained, table, charts, one picture per (scene, method) plus the truth
  const std::string html = ft::ReadFile(Report("leaderboard.html"));
  EXPECT_THAT(html, HasSubstr("<table class=\"leaderboard\""));
  EXPECT_THAT(html, HasSubstr("data:image/png;base64,"));
  EXPECT_THAT(html, Not(HasSubstr("http://example")));
  std::size_t pictures = 0;
  for (std::size_t at = 0; (at = html.find("<svg class=\"traj\"", at)) != std::string::npos; ++at) {
    ++pictures;
  }
  EXPECT_EQ(pictures, kScenes * (kMethods.size() + 1));
  EXPECT_THAT(html, HasSubstr("<svg class=\"chart\" data-metric=\"fvmd\""));
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
}

TEST_F(FullRunTest, ExternalGroundTruthScoresTheFloorOfEveryDistance) {
  const ft::Json board = Board();
  EXPECT_EQ(Metric(board, "external:truth", "best_of_k"), 0.0);
  EXPECT_EQ(Metric(board, "external:truth", "mse_min"), 0.0);
  // FD of a set with itself is -2 * 1024 * 1e-5 (the always-added eps), i.e. ~0
  EXPECT_NEAR(Metric(board, "external:truth", "fvmd"), 0.0, 0.05);
  EXPECT_NEAR(Metric(board, "external:truth", "fvmd_s"), 0.0, 0.05);
  EXPECT_DOUBLE_EQ(Metric(board, "external:truth", "kappa"),
                   Metric(board, "external:truth", "kappa_gt"));
  // the unbiased energy distance of a set against itself is at or just below 0
  EXPECT_LE(Metric(board, "external:truth", "energy_distance"), 0.0);
}

// Every metric but LRTL (rigidity: static is perfectly rigid) and mse_mean: the mean over all
// (sample, truth) pairs rewards collapsing onto the mean. For a perfect sampler its expectation
// is 2 Var (two independent futures), for static Var + |mean motion|^2, so a sampler of the true
// distribution beats static there only where the motion's spread is smaller than its mean, which
// this tiny set does not guarantee (measured here: oracle 307 px^2, static 197 px^2). What the
// test checks there instead: the oracle's mse_mean exceeds its mse_meant (spread is charged
// twice), and static's mse_mean and mse_meant coincide (all its samples are the same).
TEST_F(FullRunTest, OracleOnTheDataEngineBeatsStaticOnEveryMetricButLrtl) {
  const ft::Json board = Board();
  const std::string oracle = "oracle-resim:bullet";
  for (const char* key :
       {"fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_meant", "energy_distance"}) {
    EXPECT_LT(Metric(board, oracle, key), Metric(board, "static", key)) << key;
  }
  EXPECT_GT(Metric(board, oracle, "mse_mean"), Metric(board, oracle, "mse_meant"));
  EXPECT_NEAR(Metric(board, "static", "mse_mean"), Metric(board, "static", "mse_meant"),
              1e-9 * Metric(board, "static", "mse_mean"));
  // kappa: closer to the ground truth's sample variance (static has none)
  const double gt = Metric(board, oracle, "kappa_gt");
  EXPECT_EQ(Metric(board, "static", "kappa"), 0.0);
  EXPECT_LT(std::fabs(Metric(board, oracle, "kappa") - gt),
            std::fabs(Metric(board, "static", "kappa") - gt));
}

TEST_F(FullRunTest, ARerunWithTheSameArgumentsReusesEveryResult) {
  const ft::Json before = Board();
  const ToolResult again = RunTool("run-benchmark", *args_);
  ASSERT_EQ(again.code, 0) << again.output;
  const ft::Json after = Board();
  EXPECT_EQ(after.at("timings").at("predictions_computed"), 0);
  EXPECT_EQ(after.at("timings").at("predictions_reused"), kScenes * kMethods.size());
  for (const auto& m : kMethods) {
    EXPECT_EQ(MethodEntry(after, m).at("metrics"), MethodEntry(before, m).at("metrics")) << m;
  }
}

TEST_F(FullRunTest, ChangingTheSamplesRecomputes) {
  const fs::path out = root_->path() / "report-k4";
  const ToolResult r =
      RunTool("run-benchmark",
              "--data " + Q(Data()) + " --methods static --samples 4 --threads 1 --out " + Q(out));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(ft::ReadJsonFile(out / "leaderboard.json").at("timings").at("predictions_computed"),
            kScenes);
}

TEST(RunBenchmarkCli, UnknownMethodListsTheValidOnes) {
  const fs::path out = FreshTempDir("ft_bench_cli");
  ft::WriteFileAtomic(out / "leaderboard.md", std::string("# stale\n"));  // must not survive
  const ToolResult r = RunTool(
      "run-benchmark", "--data " + Q(Data()) + " --methods static,telepathy --out " + Q(out));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("unknown forecaster 'telepathy'"));
  EXPECT_THAT(r.output,
              HasSubstr("(valid: external-tracker:<name>=<dir>, external:<name>=<dir>, "));
  EXPECT_THAT(r.output, HasSubstr("nearest-neighbour, oracle-resim:bullet"));
  EXPECT_FALSE(fs::exists(out / "leaderboard.md"));
  fs::remove_all(out);
}

TEST(RunBenchmarkCli, RunnerFlagsWithoutDataAreAnError) {
  const ToolResult r = RunTool("run-benchmark", "--methods static");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--methods needs --data"));
}

TEST(RunBenchmarkCli, AReportFolderThatCannotBeMadeIsBadInput) {
  const fs::path dir = FreshTempDir("ft_bench_cli_out");
  ft::WriteFileAtomic(dir / "file", std::string("a file, not a folder\n"));
  const ToolResult r =
      RunTool("run-benchmark", "--data " + Q(Data()) + " --methods static --samples 4 --out " +
                                   Q(dir / "file" / "report"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("run-benchmark: --out: cannot create"));
  fs::remove_all(dir);
}

TEST(RunBenchmarkCli, HelpDocumentsTheExitCodes) {
  const ToolResult r = RunTool("run-benchmark", "--help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Exit codes: 0 success; 2 bad input"));
}

TEST(RunBenchmarkCli, ListPrintsTheRegistry) {
  const ToolResult r = RunTool("run-benchmark", "--list");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nearest-neighbour\t"));
  EXPECT_THAT(r.output, HasSubstr("oracle-resim:bullet\t"));
}

// --- bad external predictions: one table of cases --------------------------------------------

struct BadCase {
  const char* name;
  // breaks the predictions folder (valid ground-truth copies) and returns the named file
  std::function<fs::path(const fs::path& preds, const fs::path& outside)> corrupt;
  const char* message;  // a distinctive part of the error
};

std::vector<float> GroundTruth(const char* id) {
  const ft::NpyArray a = ft::ReadNpy(Data() / "eval-id" / id / "tracks.npy");
  const float* x = a.Data<float>();
  return std::vector<float>(x, x + a.NumElements());
}

const BadCase kBadCases[] = {
    {"missing_scene",
     [](const fs::path& p, const fs::path&) {
       fs::remove(p / "eval-id/00001/tracks.npy");
       return p / "eval-id/00001/tracks.npy";
     },
     "missing"},
    {"wrong_shape",
     [](const fs::path& p, const fs::path&) {
       std::vector<float> x = GroundTruth("00000");
       x.resize(x.size() / kFutures * (kFutures - 1));
       ft::WriteNpy(p / "eval-id/00000/tracks.npy", {kFutures - 1, 24, 16, 16, 2}, x);
       return p / "eval-id/00000/tracks.npy";
     },
     "got float32 [5, 24, 16, 16, 2]"},
    {"wrong_dtype",
     [](const fs::path& p, const fs::path&) {
       const std::vector<float> x = GroundTruth("00001");
       const std::vector<double> d(x.begin(), x.end());
       ft::WriteNpy(p / "eval-id/00001/tracks.npy", ft::DType::kFloat64, {kFutures, 24, 16, 16, 2},
                    d.data());
       return p / "eval-id/00001/tracks.npy";
     },
     "got float64 [6, 24, 16, 16, 2]"},
    {"nan",
     [](const fs::path& p, const fs::path&) {
       std::vector<float> x = GroundTruth("00000");
       x[x.size() / 2] = std::numeric_limits<float>::quiet_NaN();
       ft::WriteNpy(p / "eval-id/00000/tracks.npy", {kFutures, 24, 16, 16, 2}, x);
       return p / "eval-id/00000/tracks.npy";
     },
     "non-finite value nan at [3, 0, 0, 0, 0]"},
    {"corrupt_file",
     [](const fs::path& p, const fs::path&) {
       ft::WriteFileAtomic(p / "eval-id/00000/tracks.npy", std::string("not an npy file"));
       return p / "eval-id/00000/tracks.npy";
     },
     "tracks.npy"},
    {"path_outside_the_folder",
     [](const fs::path& p, const fs::path& outside) {
       // the scene's folder is elsewhere: an absolute link out of the predictions folder
       fs::create_directories(outside / "elsewhere");
       fs::rename(p / "eval-id/00001/tracks.npy", outside / "elsewhere/tracks.npy");
       fs::remove_all(p / "eval-id/00001");
       fs::create_directory_symlink(outside / "elsewhere", p / "eval-id/00001");
       return p / "eval-id/00001/tracks.npy";
     },
     "outside the predictions folder"},
    {"symlink_escaping",
     [](const fs::path& p, const fs::path& outside) {
       // a relative link that climbs out: eval-id/00000/tracks.npy -> ../../../outside/x.npy
       fs::create_directories(outside);
       fs::rename(p / "eval-id/00000/tracks.npy", outside / "x.npy");
       fs::create_symlink(fs::path("../../..") / outside.filename() / "x.npy",
                          p / "eval-id/00000/tracks.npy");
       return p / "eval-id/00000/tracks.npy";
     },
     "(through the symlink"},
    {"fifo",
     [](const fs::path& p, const fs::path&) {
       // a FIFO where the .npy should be: refused at once, never opened for a read that blocks
       fs::remove(p / "eval-id/00001/tracks.npy");
       ::mkfifo((p / "eval-id/00001/tracks.npy").c_str(), 0644);
       return p / "eval-id/00001/tracks.npy";
     },
     "not a regular file"},
    {"symlink_loop",
     [](const fs::path& p, const fs::path&) {
       fs::remove(p / "eval-id/00000/tracks.npy");
       fs::create_symlink("tracks.npy", p / "eval-id/00000/tracks.npy");
       return p / "eval-id/00000/tracks.npy";
     },
     "cannot be resolved (Too many levels of symbolic links)"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadExternalTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadExternalTest, ExitsWithCode2NamingTheFileAndLeavesNoLeaderboard) {
  const fs::path dir = FreshTempDir("ft_bench_bad");
  const fs::path preds = dir / "preds", out = dir / "report", outside = dir / "outside";
  WriteGroundTruthPredictions(preds);
  const fs::path named = GetParam().corrupt(preds, outside);
  // a stale leaderboard of an earlier, successful run must not survive a failed one
  fs::create_directories(out);
  ft::WriteFileAtomic(out / "leaderboard.md", std::string("# stale\n"));

  const ToolResult r = RunTool(
      "run-benchmark", "--data " + Q(Data()) + " --methods static,external:mine=" + preds.string() +
                           " --samples " + std::to_string(kFutures) + " --out " + Q(out));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(named.string()));
  EXPECT_THAT(r.output, HasSubstr("expected float32 [K, T, Gy, Gx, 2] = [6, 24, 16, 16, 2]"));
  EXPECT_THAT(r.output, HasSubstr(GetParam().message));
  EXPECT_EQ(Lines(r.output).size(), 1u) << "one-line error expected:\n" << r.output;
  for (const char* f :
       {"leaderboard.md", "leaderboard.csv", "leaderboard.json", "leaderboard.html"}) {
    EXPECT_FALSE(fs::exists(out / f)) << f;
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_THAT(e.path().filename().string(), Not(HasSubstr("leaderboard"))) << e.path();
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadExternalTest, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
