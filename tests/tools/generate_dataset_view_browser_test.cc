// The viewer (`generate-dataset view`) in a real browser: headless Chromium (Debian package
// `chromium`) opens the page from file:// and is driven as a user would drive it (clicks, the
// arrow keys on the frame slider) over the DevTools protocol (tests/support/headless_browser.h).
// The drawn track heads must sit where tracks.npy says, in the recorded positions and in the
// canvas's pixels, for the frame and the future chosen; the masks, depth and flow, the
// collisions and the side-by-side futures show; a 1,000-scene split loads one list page and then
// one scene and its future, and a scene appears in under a second (asserted where the machine is
// not oversubscribed). Skipped when Chromium is not installed; FT_VIEWER_SCREENSHOT=<png> keeps a
// screenshot (docs/images/viewer.png).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "metrics/point_tracks.h"
#include "tests/benchmarks/benchmark_test_data.h"
#include "tests/support/headless_browser.h"

namespace {

namespace fs = std::filesystem;
using ::ft::Json;
using ::ft::benchmarks::testing::FreshTempDir;
using ::ft::benchmarks::testing::RunTool;
using ::ft::benchmarks::testing::ToolResult;
using ::ft::testing::HeadlessPage;
using ::testing::HasSubstr;

constexpr const char* kReady = "document.getElementById('stage').dataset.ready === '1'";

std::string Url(const fs::path& viewer, const std::string& fragment = "") {
  return "file://" + fs::absolute(viewer / "index.html").string() + fragment;
}

// The stage drawn for this scene, these futures and this frame.
std::string Shown(const std::string& scene, const std::string& futures, int frame) {
  return std::string(kReady) + " && document.getElementById('stage').dataset.scene === '" + scene +
         "' && document.getElementById('stage').dataset.futures === '" + futures +
         "' && document.getElementById('stage').dataset.frame === '" + std::to_string(frame) + "'";
}

int Count(HeadlessPage& page, const std::string& selector) {
  return page.Evaluate("document.querySelectorAll(\"" + selector + "\").length").get<int>();
}

// Every drawn head of future `f`'s panel at frame t against tracks.npy and visible.npy (positions
// to half the data scripts' step of 1/64 px at 128 px), and the canvas's pixels under a few
// visible ones; returns the number of heads.
int ExpectHeadsMatch(HeadlessPage& page, int f, int t, const ft::NpyArray& tracks,
                     const ft::NpyArray& visible) {
  const int T = static_cast<int>(tracks.shape[1]), G = static_cast<int>(tracks.shape[2]);
  const std::string canvas =
      "document.querySelector('.panel[data-future=\"" + std::to_string(f) + "\"] canvas.tracks')";
  const Json heads = Json::parse(page.Evaluate(canvas + ".dataset.heads").get<std::string>());
  int checked_pixels = 0;
  for (const Json& h : heads) {
    const int p = h.at(0).get<int>();
    const std::size_t at = ((static_cast<std::size_t>(f) * T + t) * G * G + p);
    const float* xy = tracks.Data<float>() + at * 2;
    EXPECT_NEAR(h.at(1).get<double>(), xy[0], 1.0 / 128 + 1e-4) << "future " << f << " point " << p;
    EXPECT_NEAR(h.at(2).get<double>(), xy[1], 1.0 / 128 + 1e-4) << "future " << f << " point " << p;
    const int vis = visible.Data<std::uint8_t>()[at];
    EXPECT_EQ(h.at(3).get<int>(), vis) << "future " << f << " point " << p;
    // the pixel under a visible head inside the picture is painted
    if (vis == 1 && checked_pixels < 8 && p % 7 == 0) {
      const Json alpha = page.Evaluate(
          "(function () { var c = " + canvas + ", s = c.width / " + std::to_string(128) +
          "; return c.getContext('2d').getImageData(Math.floor(" + std::to_string(xy[0]) +
          " * s), Math.floor(" + std::to_string(xy[1]) + " * s), 1, 1).data[3]; })()");
      EXPECT_GT(alpha.get<int>(), 0) << "no head drawn at point " << p;
      ++checked_pixels;
    }
  }
  return static_cast<int>(heads.size());
}

// The 1-minute load average per core: runnable processes competing for each core.
double LoadPerCore() {
  double load[1] = {0};
  if (::getloadavg(load, 1) != 1) return 0;
  return load[0] / std::max(1u, std::thread::hardware_concurrency());
}

class ViewerBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!ft::testing::ChromiumAvailable()) {
      GTEST_SKIP() << ft::testing::ChromiumPath()
                   << " not found (apt-get install chromium, or set FT_CHROMIUM)";
    }
    dir_ = FreshTempDir("ft_view_browser");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(ViewerBrowser, SliderFuturesAndLayersDrawTheTracksWhereTheDataSays) {
  const fs::path data = dir_ / "data";
  const ToolResult made =
      RunTool("generate-dataset", "--out '" + data.string() +
                                      "' --split eval-id --scenes 2 --futures 3 --resolution 128 "
                                      "--grid 16 --frames all --outputs all --threads 2 --seed 5");
  ASSERT_EQ(made.code, 0) << made.output;
  const ToolResult viewed = RunTool("generate-dataset", "view '" + data.string() + "'");
  ASSERT_EQ(viewed.code, 0) << viewed.output;
  EXPECT_THAT(viewed.output, HasSubstr("eval-id.view/index.html"));
  const fs::path scene = data / "eval-id" / "00001";
  const ft::NpyArray tracks = ft::ReadNpy(scene / "tracks.npy");
  const ft::NpyArray visible = ft::ReadNpy(scene / "visible.npy");
  const ft::NpyArray query_objects = ft::ReadNpy(scene / "query_objects.npy");

  HeadlessPage page(dir_ / "profile", 1400, 1000, dir_ / "chromium.log");
  page.Open(Url(data / "eval-id.view"));
  ASSERT_TRUE(page.WaitFor("document.getElementById('list').dataset.ready === '1'"))
      << page.Evaluate("document.body.dataset.error || ''");
  EXPECT_EQ(Count(page, "#thumbs a"), 2);
  EXPECT_EQ(Count(page, "script[data-kind=page]"), 1);
  EXPECT_EQ(Count(page, "script[data-kind=scene]"), 0);

  // a thumbnail opens its scene, future 0 at frame 0: the heads are the query grid
  page.Click("#thumbs a[data-scene='00001']");
  ASSERT_TRUE(page.WaitFor(Shown("00001", "0", 0)))
      << page.Evaluate("document.body.dataset.error || ''");
  const double shown_ms = std::stod(
      page.Evaluate("document.getElementById('stage').dataset.shownMs").get<std::string>());
  std::printf("scene 00001 shown %.1f ms after its thumbnail was clicked\n", shown_ms);
  EXPECT_GT(shown_ms, 0.0);  // the time a scene takes is asserted on the 1,000-scene split
  EXPECT_EQ(Count(page, "script[data-kind=scene]"), 1);
  EXPECT_EQ(Count(page, "script[data-kind=future]"), 1);
  EXPECT_EQ(ExpectHeadsMatch(page, 0, 0, tracks, visible), 16 * 16);

  // the slider, moved with the arrow keys as a user would: frame 5
  page.Evaluate("document.getElementById('frame').focus()");
  for (int i = 0; i < 5; ++i) page.Press("ArrowRight", 39);
  ASSERT_TRUE(page.WaitFor(Shown("00001", "0", 5)));
  EXPECT_EQ(ExpectHeadsMatch(page, 0, 5, tracks, visible), 16 * 16);

  // another future, by its button: the same frame of future 2
  page.Click("#future-buttons button[data-future='2']");
  ASSERT_TRUE(page.WaitFor(Shown("00001", "2", 5)));
  EXPECT_EQ(ExpectHeadsMatch(page, 2, 5, tracks, visible), 16 * 16);
  EXPECT_EQ(Count(page, "script[data-kind=future]"), 2);

  // its collisions: one mark on the timeline and one row each, as events.json lists them
  const ft::Json events = ft::ReadJsonFile(scene / "frames/f002/events.json");
  const int collisions = static_cast<int>(events.at("collisions").size());
  EXPECT_GT(collisions, 0);
  EXPECT_EQ(Count(page, "#timeline .track[data-future='2'] i"), collisions);
  EXPECT_EQ(Count(page, "#collisions tbody tr"), collisions);

  // moving points only, then one object's: the counts of the data
  page.Evaluate(
      "var s = document.getElementById('tracks'); s.value = 'moving'; "
      "s.dispatchEvent(new Event('change'))");
  ASSERT_TRUE(page.WaitFor(std::string(kReady) +
                           " && document.getElementById('stage').dataset.tracks === 'moving'"));
  const int T = static_cast<int>(tracks.shape[1]), P = 16 * 16;
  const ft::metrics::PointTrackView future2{tracks.Data<float>() + 2 * T * P * 2,
                                            visible.Data<std::uint8_t>() + 2 * T * P, T, P};
  int moving = 0;
  for (std::uint8_t m : ft::metrics::MovingPoints(future2, 2.0, 2.0)) moving += m;
  EXPECT_EQ(ExpectHeadsMatch(page, 2, 5, tracks, visible), moving);
  EXPECT_GT(moving, 0);
  page.Evaluate(
      "var s = document.getElementById('tracks'); s.value = 'object'; "
      "s.dispatchEvent(new Event('change')); var o = document.getElementById('object'); "
      "o.value = '1'; o.dispatchEvent(new Event('change'))");
  ASSERT_TRUE(page.WaitFor(std::string(kReady) +
                           " && document.getElementById('stage').dataset.tracks === 'object'"));
  int on_object = 0;
  for (int p = 0; p < P; ++p) on_object += query_objects.Data<std::uint8_t>()[p] == 1;
  EXPECT_EQ(ExpectHeadsMatch(page, 2, 5, tracks, visible), on_object);

  // the masks, the depth and the flow under the tracks
  for (const std::string layer : {"mask", "depth", "flow", "rgb"}) {
    page.Click("#layers button[data-layer='" + layer + "']");
    ASSERT_TRUE(page.WaitFor(std::string(kReady) +
                             " && document.getElementById('stage').dataset.layer === '" + layer +
                             "'"))
        << layer << ": " << page.Evaluate("document.body.dataset.error || ''");
  }
  EXPECT_THAT(page.Evaluate("document.getElementById('legend').textContent").get<std::string>(),
              HasSubstr("blue (frame 0)"));

  // side by side: every future of the scene at the same frame
  page.Click("#modes button[data-mode='side']");
  ASSERT_TRUE(page.WaitFor(Shown("00001", "0,1,2", 5)));
  page.Evaluate(
      "var s = document.getElementById('tracks'); s.value = 'all'; "
      "s.dispatchEvent(new Event('change'))");
  ASSERT_TRUE(page.WaitFor(std::string(kReady) +
                           " && document.getElementById('stage').dataset.tracks === 'all'"));
  EXPECT_EQ(Count(page, "#stage .panel"), 3);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(ExpectHeadsMatch(page, f, 5, tracks, visible), P) << f;

  // play runs the frames on
  page.Click("#play");
  ASSERT_TRUE(page.WaitFor("+document.getElementById('stage').dataset.frame > 7"));
  page.Click("#play");
  EXPECT_EQ(page.Evaluate("document.body.dataset.error || ''"), "");

  // the picture: scene 00000, future 0 at frame 12
  page.Open(Url(data / "eval-id.view", "#scene=00000&future=0&frame=12&tracks=moving"));
  ASSERT_TRUE(page.WaitFor(Shown("00000", "0", 12)));
  const std::string png = page.Screenshot();
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_GT(png.size(), 50000u) << "a blank page compresses to a few kB";
  const char* keep = std::getenv("FT_VIEWER_SCREENSHOT");
  if (keep != nullptr && *keep != '\0') ft::WriteFileAtomic(keep, png);
}

TEST_F(ViewerBrowser, AThousandSceneSplitLoadsOnlyTheShownSceneAndShowsItInUnderASecond) {
  const fs::path data = dir_ / "data";
  const ToolResult made = RunTool(
      "generate-dataset", "--out '" + data.string() +
                              "' --split train --scenes 1000 --futures 1 --resolution 16 --grid 2 "
                              "--frames-per-future 2 --frames first --threads 2");
  ASSERT_EQ(made.code, 0) << made.output;
  const fs::path viewer = dir_ / "viewer";
  const ToolResult viewed =
      RunTool("generate-dataset",
              "view '" + data.string() + "' --split train --out '" + viewer.string() + "'");
  ASSERT_EQ(viewed.code, 0) << viewed.output;
  EXPECT_THAT(viewed.output, HasSubstr("1000 scene(s)"));

  HeadlessPage page(dir_ / "profile", 1280, 900, dir_ / "chromium.log");
  // the list: one page of 48 thumbnails out of 21 pages, no scene loaded
  page.Open(Url(viewer));
  ASSERT_TRUE(page.WaitFor("document.getElementById('list').dataset.ready === '1'"));
  EXPECT_EQ(Count(page, "#thumbs a"), 48);
  EXPECT_EQ(Count(page, "script[data-kind=page]"), 1);
  EXPECT_EQ(Count(page, "script[data-kind=scene]"), 0);
  EXPECT_THAT(page.Evaluate("document.getElementById('list-where').textContent").get<std::string>(),
              HasSubstr("page 1 of 21 (1000 scenes)"));
  page.Click("#list-next");
  ASSERT_TRUE(
      page.WaitFor("document.getElementById('list').dataset.page === '1' && "
                   "document.getElementById('list').dataset.ready === '1'"));
  EXPECT_EQ(Count(page, "script[data-kind=page]"), 2);

  // scenes opened by their links: each loads its script and its one future's, nothing else
  std::vector<double> shown_ms, cpu_ms;
  int futures = 0;
  for (const std::string id : {"00999", "00998", "00500"}) {
    const double cpu = page.MainThreadCpuSeconds();
    page.Evaluate("location.hash = '#scene=" + id + "'");
    ASSERT_TRUE(page.WaitFor(Shown(id, "0", 0))) << id;
    cpu_ms.push_back(1000 * (page.MainThreadCpuSeconds() - cpu));
    shown_ms.push_back(std::stod(
        page.Evaluate("document.getElementById('stage').dataset.shownMs").get<std::string>()));
    EXPECT_EQ(Count(page, "script[data-kind=scene]"), static_cast<int>(shown_ms.size()));
    EXPECT_EQ(Count(page, "script[data-kind=future]"), ++futures);
  }
  EXPECT_EQ(Count(page, "script[data-kind=page]"), 2);
  EXPECT_THAT(
      page.Evaluate("document.getElementById('scene-notes').textContent").get<std::string>(),
      HasSubstr("Frames not kept (--frames first)"));
  std::vector<double> sorted = shown_ms;
  std::sort(sorted.begin(), sorted.end());

  // a fresh page opened at a scene: its index, the scene and its future, and no list page
  HeadlessPage fresh(dir_ / "profile-fresh", 1280, 900, dir_ / "chromium-fresh.log");
  fresh.Open(Url(viewer, "#scene=00500"));
  ASSERT_TRUE(fresh.WaitFor(Shown("00500", "0", 0)));
  const auto figure = [&](const char* name) {
    return std::stod(fresh.Evaluate("document.getElementById('stage').dataset." + std::string(name))
                         .get<std::string>());
  };
  const double since_script = figure("sinceScriptMs"), since_load = figure("sinceLoadMs");
  std::printf(
      "1,000-scene split: scenes 00999, 00998, 00500 shown %.1f, %.1f, %.1f ms after they were "
      "asked for (the page's main thread busy %.1f, %.1f, %.1f ms of CPU meanwhile, the test's "
      "polling included); a fresh page at scene 00500 shown %.1f ms after its script began, "
      "%.1f ms after the browser began to load it\n",
      shown_ms[0], shown_ms[1], shown_ms[2], cpu_ms[0], cpu_ms[1], cpu_ms[2], since_script,
      since_load);
  // the page's own work for a scene, whatever else the machine runs
  for (double ms : cpu_ms) EXPECT_LT(ms, 250.0);
  // Under a second: the median of the three, and the fresh page from its script's start (the
  // browser's own start-up is not the page's). Wall-clock figures only mean that on a machine
  // that is not oversubscribed: with more than two runnable processes per core (other work
  // beside the tests) they are reported, not asserted.
  const double load = LoadPerCore();
  if (load > 2.0) {
    std::printf("timings not asserted: load average %.1f per core\n", load);
  } else {
    EXPECT_LT(sorted[1], 1000.0);
    EXPECT_LT(since_script, 1000.0);
  }
  EXPECT_EQ(Count(fresh, "script[data-kind]"), 3);
}

}  // namespace
