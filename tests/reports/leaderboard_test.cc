// The leaderboard writers: formatting helpers, what the files say of a result (title, the
// definitions' pointer, config order, marked rows), and the write/remove rule (four files,
// all or none).
#include "reports/leaderboard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/benchmarks/benchmark_test_data.h"

namespace ft::reports {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// A result of two methods on one split, no pictures.
Report SmallReport() {
  Report r;
  r.options.title = "a title";
  r.options.pictures = 0;
  benchmarks::RunConfig& c = r.result.config;
  c.data = "data";
  c.methods = {"static", "oracle-resim:bullet"};
  c.samples = 4;
  c.splits = {"eval-id"};
  benchmarks::SplitScore s;
  s.name = "eval-id";
  s.engine = "bullet";
  s.preset = "movi-a";
  s.scenes = 1;
  s.futures = 4;
  s.frames = 24;
  s.grid_y = s.grid_x = 16;
  benchmarks::MethodScore st;
  st.name = st.spec = "static";
  st.metrics.fvmd = 12.5;
  benchmarks::MethodScore oracle;
  oracle.name = oracle.spec = "oracle-resim:bullet";
  oracle.privileged = oracle.floor = true;
  oracle.metrics.fvmd = 1.25;
  s.methods = {st, oracle};
  r.result.splits = {s};
  r.result.versions = {{"futuretracks", "1.0"}, {"git_commit", "0123456789abcdef"}};
  r.pictures.resize(1);
  return r;
}

TEST(Leaderboard, FormatsMetrics) {
  EXPECT_EQ(FormatMetric(12345.6), "12346");
  EXPECT_EQ(FormatMetric(123.25), "123.2");  // 123.25 is exact in binary: round half to even
  EXPECT_EQ(FormatMetric(1.5), "1.50");
  EXPECT_EQ(FormatMetric(0.0), "0.00");
  EXPECT_EQ(FormatMetric(std::nan("")), "n/a");
}

TEST(Leaderboard, CsvHasEveryColumnWithTheIntervalBesideEachPerSceneMetric) {
  EXPECT_EQ(LeaderboardCsvHeader(),
            "split,method,fvmd,fvmd_s,fvmd_s_lo,fvmd_s_hi,best_of_k,best_of_k_lo,best_of_k_hi,"
            "mse_min,mse_min_lo,mse_min_hi,mse_mean,mse_mean_lo,mse_mean_hi,mse_meant,"
            "mse_meant_lo,mse_meant_hi,lrtl,lrtl_lo,lrtl_hi,kappa,kappa_lo,kappa_hi,kappa_gt,"
            "kappa_gt_lo,kappa_gt_hi,energy_distance,energy_distance_lo,energy_distance_hi,"
            "data_differences");
  Report r = SmallReport();
  benchmarks::MethodScore& m = r.result.splits[0].methods[0];
  m.metrics.best_of_k = 7.5;
  m.statistics.intervals.assign(metrics::MetricColumns().size(), std::nullopt);
  const std::size_t b = static_cast<std::size_t>(metrics::FindMetricColumn("best_of_k") -
                                                 metrics::MetricColumns().data());
  m.statistics.intervals[b] = metrics::Interval{6.25, 8.75};
  const std::string csv = LeaderboardCsv(r);
  EXPECT_THAT(csv, HasSubstr("\neval-id,static,12.5,,,,7.5,6.25,8.75,"));
  EXPECT_THAT(LeaderboardMarkdown(r), HasSubstr("| 7.50 ± 1.25 |"));
  const OrderedJson j = LeaderboardJson(r);
  const OrderedJson& intervals = j.at("splits")[0].at("methods")[0].at("intervals");
  EXPECT_EQ(intervals.at("best_of_k"), OrderedJson({6.25, 8.75}));
  EXPECT_TRUE(intervals.at("fvmd_s")[0].is_null());
  EXPECT_FALSE(intervals.contains("fvmd"));  // one distance over all scenes: no interval
  EXPECT_EQ(j.at("statistics").at("resamples"), metrics::kBootstrapResamples);
}

TEST(Leaderboard, MarkdownHasTheTitleTheMarkedRowsAndPointsAtTheDefinitions) {
  const std::string md = LeaderboardMarkdown(SmallReport());
  EXPECT_EQ(md.rfind("# a title\n\n", 0), 0u) << md;
  EXPECT_THAT(md, HasSubstr("| static | 12.50 |"));
  EXPECT_THAT(md, HasSubstr("| oracle-resim:bullet † (floor) | 1.25 |"));
  EXPECT_THAT(md, HasSubstr("Definitions: docs/metrics.md.\n"));
  EXPECT_THAT(md, Not(HasSubstr("METRICS.md")));
}

TEST(Leaderboard, JsonRecordsTheConfigWithTheReportsOptionsInPlace) {
  const OrderedJson j = LeaderboardJson(SmallReport());
  EXPECT_EQ(j.at("title"), "a title");
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.at("config").items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"data", "methods", "trackers", "samples", "splits",
                                            "out", "threads", "train_split", "checkpoints",
                                            "fvmd_accel", "clip_margin", "seed", "pictures",
                                            "skip_unavailable", "title"}));
  EXPECT_EQ(j.at("config").at("pictures"), 0);
}

TEST(Leaderboard, HtmlIsSelfContained) {
  const std::string html = LeaderboardHtml(SmallReport());
  EXPECT_THAT(html, HasSubstr("<title>a title</title>"));
  EXPECT_THAT(html, HasSubstr("<table class=\"leaderboard\" data-split=\"eval-id\""));
  // nothing is fetched: the one script is inline, no stylesheet, image or script is linked
  EXPECT_THAT(html, HasSubstr("<script>\n"));
  for (const char* external : {"<script src", "<link", " src=\"http", "url(http", "@import"}) {
    EXPECT_THAT(html, Not(HasSubstr(external))) << external;
  }
  EXPECT_THAT(html, Not(HasSubstr("METRICS.md")));
}

// A pictured scene links to its page in the split's viewer when one was written; otherwise the
// note names the command that writes one.
TEST(Leaderboard, HtmlPicturesLinkToTheViewerOrNameTheCommand) {
  Report r = SmallReport();
  ScenePicture p;
  p.id = "00000";
  p.width = p.height = 64;
  p.frames = 2;
  p.points = 1;
  p.truth.xy = {4, 4, 6, 5};
  p.methods = {p.truth, p.truth};
  r.pictures[0] = {p};
  std::string html = LeaderboardHtml(r);
  EXPECT_THAT(html, Not(HasSubstr("<a class=\"view\"")));
  EXPECT_THAT(html, HasSubstr("<code>generate-dataset view data --split eval-id</code> writes a "
                              "viewer of every scene"));
  r.pictures[0][0].viewer_link = "../data/eval-id.view/index.html#scene=00000";
  html = LeaderboardHtml(r);
  const std::string link =
      "<a class=\"view\" href=\"../data/eval-id.view/index.html#scene=00000\" title=\"scene 00000 "
      "in the viewer\"><div class=\"frame f0\"";
  std::size_t links = 0;
  for (std::size_t at = html.find(link); at != std::string::npos; at = html.find(link, at + 1)) {
    ++links;
  }
  EXPECT_EQ(links, 3u);  // the truth and both methods
  EXPECT_THAT(html, HasSubstr("A picture opens its scene in the split's viewer."));
  EXPECT_THAT(html, Not(HasSubstr("<code>generate-dataset view")));
}

TEST(Leaderboard, HtmlRowsAreSortedByTheHeadlineMetricWithPrivilegedRowsApart) {
  Report r = SmallReport();
  auto& methods = r.result.splits[0].methods;
  methods[0].metrics.fvmd_s = 30.0;  // static
  methods[1].metrics.fvmd_s = 1.0;   // the floor: best, but privileged
  benchmarks::MethodScore nn = methods[0];
  nn.name = nn.spec = "nearest-neighbour";
  nn.metrics.fvmd_s = 20.0;
  methods.push_back(nn);
  const std::string html = LeaderboardHtml(r);
  const std::size_t a = html.find("<td class=\"name\">nearest-neighbour");
  const std::size_t b = html.find("<td class=\"name\">static");
  const std::size_t refs = html.find("<tbody class=\"references\">");
  const std::size_t c = html.find("<td class=\"name\">oracle-resim:bullet");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(refs, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_LT(b, refs);
  EXPECT_LT(refs, c);
}

// Methods that could not run on a split are listed under its table in the markdown, the JSON
// and the HTML, and only then: a leaderboard without any has the bytes it had before the list
// existed. The CSV holds the rows of the methods that ran.
TEST(Leaderboard, MethodsNotRunAreListedOnlyWhenThereAreAny) {
  const Report plain = SmallReport();
  const std::string md = LeaderboardMarkdown(plain);
  EXPECT_THAT(md, Not(HasSubstr("Not run")));
  EXPECT_FALSE(LeaderboardJson(plain).at("splits")[0].contains("methods_not_run"));
  EXPECT_THAT(LeaderboardHtml(plain), Not(HasSubstr("not-run")));

  Report r = SmallReport();
  const std::string why =
      "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split "
      "'eval-id' was kept with --frames first (generate it with --frames all)";
  r.result.splits[0].methods_not_run = {why};
  // the list is the markdown's only difference, placed after the split's table
  std::string listed = LeaderboardMarkdown(r);
  const std::string entry = "\nNot run on this split:\n- " + why + "\n";
  const std::size_t at = listed.find(entry);
  ASSERT_NE(at, std::string::npos) << listed;
  EXPECT_GT(at, listed.find("| oracle-resim:bullet † (floor) | 1.25 |"));
  EXPECT_EQ(listed.erase(at, entry.size()), md);
  const OrderedJson split = LeaderboardJson(r).at("splits")[0];
  EXPECT_EQ(split.at("methods_not_run"), OrderedJson::array({why}));
  std::vector<std::string> keys;
  for (const auto& [key, value] : split.items()) keys.push_back(key);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"name", "engine", "preset", "scenes", "futures", "frames",
                                      "grid", "methods", "methods_not_run", "point_tracking"}));
  EXPECT_THAT(LeaderboardHtml(r),
              HasSubstr("<p class=\"note not-run\">Not run on this split: forecaster-2f: needs "
                        "frame 1 of the true futures"));
  EXPECT_EQ(LeaderboardCsv(r), LeaderboardCsv(plain));
}

TEST(Leaderboard, WritesAllFourFilesAndRemovesThem) {
  const fs::path out = benchmarks::testing::FreshTempDir("ft_reports_write");
  WriteLeaderboard(SmallReport(), out);
  for (const fs::path& f : LeaderboardFiles(out)) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  EXPECT_EQ(ReadFile(out / "leaderboard.csv").substr(0, LeaderboardCsvHeader().size() + 1),
            LeaderboardCsvHeader() + "\n");
  RemoveLeaderboard(out);
  for (const fs::path& f : LeaderboardFiles(out)) EXPECT_FALSE(fs::exists(f)) << f;
  RemoveLeaderboard(out / "not-there");  // nothing to remove is fine
  fs::remove_all(out);
}

TEST(ReportOptions, RejectANegativePictureCount) {
  ReportOptions o;
  o.pictures = -1;
  EXPECT_THROW(CheckReportOptions(o), InputError);
  EXPECT_NO_THROW(CheckReportOptions(ReportOptions{}));
}

}  // namespace
}  // namespace ft::reports
