// The HTML leaderboard in a real browser: headless Chromium (Debian package `chromium`) loads
// leaderboard.html from disk with the network off, and the rendered DOM must hold the table,
// the metric charts (a log axis where values span decades) and every trajectory picture; it
// fits a 1280 px and a 1920 px window, sorts by the column asked for, and its pictures link to
// their scenes in the split's viewer; a screenshot is taken too. Skipped when
// Chromium is not installed. Set FT_CHROMIUM to use another binary, and
// FT_LEADERBOARD_SCREENSHOT=<png> to keep the screenshot (docs/images/leaderboard.png).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/atomic_file.h"
#include "tests/benchmarks/benchmark_test_data.h"
#include "tests/support/headless_browser.h"

namespace {

namespace fs = std::filesystem;
using ::ft::benchmarks::testing::FreshTempDir;
using ::ft::benchmarks::testing::MakeTinyDataset;
using ::ft::benchmarks::testing::RunCommand;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::testing::HasSubstr;

std::string Chromium() { return ::ft::testing::ChromiumPath(); }

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
  return n;
}

// Chromium with everything that could reach a network or a profile turned off.
std::string ChromiumCommand(const fs::path& profile) {
  std::string command = "'" + Chromium() + "'";
  for (const std::string& flag : ::ft::testing::ChromiumFlags(profile))
    command += " '" + flag + "'";
  return command;
}

TEST(RunBenchmarkBrowser, RenderedReportHasTheTableChartsAndPictures) {
  if (!::ft::testing::ChromiumAvailable()) {
    GTEST_SKIP() << Chromium() << " not found (apt-get install chromium, or set FT_CHROMIUM)";
  }
  const fs::path dir = FreshTempDir("ft_bench_browser");
  const std::string error = MakeTinyDataset(dir / "data", 2, 4, 4);
  ASSERT_EQ(error, "") << error;
  // the split's viewer, to which the pictures then link
  const ToolResult view = RunTool("generate-dataset", "view '" + (dir / "data").string() + "'");
  ASSERT_EQ(view.code, 0) << view.output;
  const ToolResult run =
      RunTool("run-benchmark",
              "--data '" + (dir / "data").string() +
                  "' --methods static,nearest-neighbour,oracle-resim:bullet,oracle-resim:ode"
                  " --samples 4 --threads 2 --out '" +
                  (dir / "report").string() + "'");
  ASSERT_EQ(run.code, 0) << run.output;
  const std::string url = "file://" + fs::absolute(dir / "report/leaderboard.html").string();

  // the DOM after loading and rendering, in a window `width` px wide, at `fragment`
  const auto dom_at = [&](int width, const std::string& fragment) {
    const std::string tag = std::to_string(width) + (fragment.empty() ? "" : "-sorted");
    const fs::path dom_file = dir / ("dom-" + tag + ".html");
    const ToolResult dump = RunCommand(
        "( timeout 120 " + ChromiumCommand(dir / ("profile-" + tag)) +
        " --window-size=" + std::to_string(width) + ",900 --dump-dom '" + url + fragment + "' > '" +
        dom_file.string() + "' 2> '" + (dir / "dom.err").string() + "' )");
    EXPECT_EQ(dump.code, 0) << ft::ReadFile(dir / "dom.err");
    return ft::ReadFile(dom_file);
  };
  const std::string dom = dom_at(1280, "");
  EXPECT_THAT(dom, HasSubstr("<table class=\"leaderboard\" data-split=\"eval-id\""));
  // one row per method, and the point-tracking table's row of the built-in static tracker
  EXPECT_EQ(Count(dom, "<tr class="), 4u + 1u);
  EXPECT_THAT(dom, HasSubstr("<table class=\"tracking\" data-split=\"eval-id\">"));
  EXPECT_THAT(dom, HasSubstr("<tr class=\"method\"><td class=\"name\">static</td>"));
  EXPECT_THAT(dom,
              HasSubstr("<tr class=\"privileged floor\"><td class=\"name\">oracle-resim:bullet"));
  EXPECT_EQ(Count(dom, "<svg class=\"chart\""), 9u);           // one chart per metric
  EXPECT_EQ(Count(dom, "<svg class=\"traj\""), 2u * (4 + 1));  // scenes x (truth + methods)
  EXPECT_EQ(Count(dom, "<figcaption>"), 2u * (4 + 1));
  EXPECT_GE(Count(dom, "<path d=\"M"), 2u * (4 + 1));
  EXPECT_THAT(dom, HasSubstr("data:image/png;base64,iVBORw0KGgo"));  // frame 0, inline
  // every picture opens its scene in the viewer, by a link that reaches the page
  EXPECT_EQ(Count(dom, "<a class=\"view\" href=\"../data/eval-id.view/index.html#scene=0000"),
            2u * (4 + 1));
  EXPECT_TRUE(fs::is_regular_file(dir / "report/../data/eval-id.view/index.html"));
  // LRTL spans decades (static's tracks are rigid to 1e-12 px): a log axis, said on the chart
  EXPECT_THAT(dom, HasSubstr("data-metric=\"lrtl\" data-scale=\"log\""));
  EXPECT_THAT(dom, HasSubstr("LRTL ↓ (log scale)"));
  // nothing is wider than the window, at 1280 px and at 1920 px (the script records it)
  EXPECT_THAT(dom, HasSubstr("data-overflow=\"no\""));
  EXPECT_THAT(dom_at(1920, ""), HasSubstr("data-overflow=\"no\""));

  // sorted by the headline metric by default, by another column when asked: within each body
  // the rows' values of that column ascend, and the privileged rows stay in their own body
  for (const std::string key : {"fvmd_s", "best_of_k"}) {
    const std::string d = key == "fvmd_s" ? dom : dom_at(1280, "#sort=" + key);
    EXPECT_THAT(d, HasSubstr("data-sorted-by=\"" + key + "\"")) << key;
    const std::string refs = "<tbody class=\"references\">";
    ASSERT_NE(d.find(refs), std::string::npos);
    for (const std::string& body : {d.substr(0, d.find(refs)), d.substr(d.find(refs))}) {
      const std::string cell = "<td data-metric=\"" + key + "\" data-value=\"";
      double last = -1e300;
      int rows = 0;
      for (std::size_t at = body.find(cell); at != std::string::npos;
           at = body.find(cell, at + 1)) {
        const double v = std::stod(body.substr(at + cell.size()));
        EXPECT_LE(last, v) << key;
        last = v;
        ++rows;
      }
      EXPECT_EQ(rows, 2) << key;  // two methods, two privileged references
    }
  }

  // and the pixels: a screenshot of the page
  const char* keep = std::getenv("FT_LEADERBOARD_SCREENSHOT");
  const fs::path shot = keep != nullptr && *keep != '\0' ? fs::path(keep) : dir / "shot.png";
  const ToolResult screenshot =
      RunCommand("( timeout 120 " + ChromiumCommand(dir / "profile-shot") +
                 " --window-size=1280,2000 '--screenshot=" + fs::absolute(shot).string() + "' '" +
                 url + "' > '" + (dir / "shot.err").string() + "' 2>&1 )");
  ASSERT_EQ(screenshot.code, 0) << ft::ReadFile(dir / "shot.err");
  ASSERT_TRUE(fs::is_regular_file(shot));
  const std::string png = ft::ReadFile(shot);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_GT(png.size(), 50000u) << "a blank page compresses to a few kB";
  fs::remove_all(dir);
}

}  // namespace
