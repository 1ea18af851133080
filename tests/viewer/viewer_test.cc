// The viewer's writer (viewer/viewer.h) on a dataset made by the generator (2 scenes x 2
// futures, 64 px, every output): the page and every data script are written, a future's script
// holds its tracks to half a step, its visibility, moving points, kept frames and collisions as
// the dataset has them, the links reach the dataset's files from wherever the folder is; a
// damaged dataset is refused naming the file with the previous viewer left as it was, and so
// are an --out inside the data, a split the dataset lacks and a folder another writer holds.
#include "viewer/viewer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/atomic_file.h"
#include "core/base64.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/npy.h"
#include "core/png.h"
#include "core/writer_lock.h"
#include "generator/generator.h"
#include "metrics/point_tracks.h"
#include "tests/support/temp_tree.h"
#include "viewer/viewer_page.h"

namespace ft::viewer {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

// The value a data script passes to its function.
OrderedJson ScriptValue(const fs::path& script, const std::string& function) {
  const std::string text = ReadFile(script);
  EXPECT_EQ(text.rfind(function + "(", 0), 0u) << script;
  EXPECT_EQ(text.substr(text.size() - 3), ");\n") << script;
  return ParseOrderedJson(text.substr(function.size() + 1, text.size() - function.size() - 4),
                          script.string());
}

// A link of a data script, made a path again (the test folders need no unescaping but %2F-free
// names; the escaping itself is viewer_layout_test's).
fs::path Resolve(const fs::path& viewer, const OrderedJson& link) {
  return (viewer / link.get<std::string>()).lexically_normal();
}

class ViewerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test_support::TempDir("viewer_writer");
    generator::GenerateConfig c;
    c.out = dir_->path() / "source";
    c.split = "eval-id";
    c.scenes = 2;
    c.futures = 2;
    c.seed = 11;
    c.frames = dataset::FramesKept::kAll;
    c.resolution = 64;
    c.grid = 8;
    c.frames_per_future = 6;
    c.outputs = generator::ParseOutputs("all");
    c.threads = 2;
    generator::GenerateDataset(c);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  // A copy of the generated dataset of this test's own.
  fs::path Dataset() {
    const fs::path d =
        dir_->path() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(d);
    fs::copy(dir_->path() / "source", d, fs::copy_options::recursive);
    return d;
  }
  static test_support::TempDir* dir_;
};
test_support::TempDir* ViewerTest::dir_ = nullptr;

TEST_F(ViewerTest, WritesThePageAndTheDataOfEveryScene) {
  const fs::path data = Dataset();
  const ViewerSummary s = WriteViewer({data, "eval-id", "", 2});
  const fs::path viewer = data / "eval-id.view";
  EXPECT_EQ(s.page, viewer / "index.html");
  EXPECT_EQ(s.scenes, 2);
  EXPECT_EQ(s.futures, 4);
  EXPECT_GT(s.files_checked, 2 * 2 * 6 * 2);  // at least every frame's PNGs
  EXPECT_EQ(ReadFile(s.page), std::string(ViewerPageHtml()));
  // the page is self-contained: nothing fetched from a network, no marker left unfilled
  const std::string page(ViewerPageHtml());
  for (const char* external : {"http:", "https:", "<link", "@import", "/*@VIEWER"}) {
    EXPECT_THAT(page, Not(HasSubstr(external))) << external;
  }

  const OrderedJson index = ScriptValue(viewer / "data/index.js", "ftViewer.index");
  EXPECT_EQ(index["split"], "eval-id");
  EXPECT_EQ(index["scenes"], 2);
  EXPECT_EQ(index["futures"], 2);
  EXPECT_EQ(index["frames"], 6);
  EXPECT_EQ(index["grid"], 8);
  EXPECT_EQ(index["width"], 64);
  EXPECT_EQ(index["track_step"], 1.0 / 64);
  EXPECT_EQ(index["outputs"], OrderedJson({"rgb", "mask", "depth", "flow", "events"}));
  ASSERT_EQ(index["pages"], OrderedJson({"data/list/p00000.js"}));
  const OrderedJson list = ScriptValue(viewer / "data/list/p00000.js", "ftViewer.page");
  ASSERT_EQ(list["scenes"].size(), 2u);
  EXPECT_EQ(list["scenes"][1]["id"], "00001");
  EXPECT_EQ(Resolve(viewer, list["scenes"][1]["thumb"]), data / "eval-id/00001/image.png");

  const OrderedJson scene = ScriptValue(viewer / "data/scenes/00001.js", "ftViewer.scene");
  EXPECT_EQ(scene["previous"], "00000");
  EXPECT_TRUE(scene["next"].is_null());
  EXPECT_EQ(scene["position"], 1);
  EXPECT_EQ(Resolve(viewer, scene["mask"]), data / "eval-id/00001/mask.png");
  // scene.json as the dataset has it, the seeds as exact decimal strings
  const OrderedJson scene_json = ParseOrderedJson(ReadFile(data / "eval-id/00001/scene.json"), "");
  EXPECT_EQ(scene["scene"]["objects"], scene_json["objects"]);
  EXPECT_EQ(scene["scene"]["seed"], std::to_string(scene_json["seed"].get<std::uint64_t>()));
  EXPECT_EQ(scene["seed"], scene["scene"]["seed"]);
  const NpyArray query = ReadNpy(data / "eval-id/00001/query_objects.npy");
  EXPECT_EQ(DecodeBase64(scene["query_objects"].get<std::string>()),
            std::string(reinterpret_cast<const char*>(query.Data<std::uint8_t>()), 64));
  ASSERT_EQ(scene["futures"],
            OrderedJson({"data/scenes/00001/f000.js", "data/scenes/00001/f001.js"}));
}

TEST_F(ViewerTest, AFuturesScriptHoldsItsTracksVisibilityFramesAndCollisions) {
  const fs::path data = Dataset();
  const fs::path viewer = data / "v";
  WriteViewer({data, "eval-id", viewer, 1});
  const fs::path scene = data / "eval-id/00001";
  const NpyArray tracks = ReadNpy(scene / "tracks.npy");
  const NpyArray visible = ReadNpy(scene / "visible.npy");
  const int T = 6, P = 64;
  for (int f = 0; f < 2; ++f) {
    const OrderedJson j = ScriptValue(
        viewer / ("data/scenes/00001/f00" + std::to_string(f) + ".js"), "ftViewer.future");
    EXPECT_EQ(j["scene"], "00001");
    EXPECT_EQ(j["future"], f);
    const int shift = j["shift"].get<int>();
    EXPECT_EQ(shift, 6);
    const std::string xy = DecodeBase64(j["tracks"].get<std::string>());
    ASSERT_EQ(xy.size(), static_cast<std::size_t>(T * P * 2 * 2));
    const float* truth = tracks.Data<float>() + static_cast<std::size_t>(f) * T * P * 2;
    const std::string bits = DecodeBase64(j["visible"].get<std::string>());
    for (int i = 0; i < T * P * 2; ++i) {
      const auto u = static_cast<std::uint16_t>(static_cast<unsigned char>(xy[2 * i]) |
                                                (static_cast<unsigned char>(xy[2 * i + 1]) << 8));
      const double v = static_cast<std::int16_t>(u) * std::ldexp(1.0, -shift);
      EXPECT_LE(std::fabs(v - std::clamp(truth[i], -64.0f, 128.0f)), std::ldexp(0.5, -shift)) << i;
    }
    for (int i = 0; i < T * P; ++i) {
      EXPECT_EQ((static_cast<unsigned char>(bits[i / 8]) >> (i % 8)) & 1,
                visible.Data<std::uint8_t>()[f * T * P + i])
          << i;
    }
    const metrics::PointTrackView view{truth, visible.Data<std::uint8_t>() + f * T * P, T, P};
    const std::vector<std::uint8_t> moving = metrics::MovingPoints(view, 4.0, 4.0);
    const std::string moving_bits = DecodeBase64(j["moving"].get<std::string>());
    for (int p = 0; p < P; ++p) {
      EXPECT_EQ((static_cast<unsigned char>(moving_bits[p / 8]) >> (p % 8)) & 1, moving[p]) << p;
    }
    // the kept frames, in the dataset, reached from a viewer folder elsewhere
    ASSERT_EQ(j["rgb"].size(), 6u);
    EXPECT_EQ(Resolve(viewer, j["rgb"][5]),
              scene / ("frames/f00" + std::to_string(f) + "/rgb_00005.png"));
    EXPECT_EQ(Resolve(viewer, j["mask"][0]),
              scene / ("frames/f00" + std::to_string(f) + "/mask_00000.png"));
    // depth and flow: the frames stacked, with their scales
    const Image8 depth = ReadPng(Resolve(viewer, j["depth"]["image"]));
    EXPECT_EQ(depth.width, 64);
    EXPECT_EQ(depth.height, 6 * 64);
    EXPECT_LT(j["depth"]["near"].get<double>(), j["depth"]["far"].get<double>());
    const Image8 flow = ReadPng(Resolve(viewer, j["flow"]["image"]));
    EXPECT_EQ(flow.channels, 3);
    EXPECT_EQ(flow.height, 6 * 64);
    EXPECT_GE(j["flow"]["max"].get<double>(), 1.0);
    const OrderedJson events =
        ParseOrderedJson(ReadFile(scene / ("frames/f00" + std::to_string(f) + "/events.json")), "");
    EXPECT_EQ(j["collisions"], events["collisions"]);
  }
}

TEST_F(ViewerTest, ADamagedDatasetIsRefusedNamingTheFileAndThePreviousViewerStays) {
  const fs::path data = Dataset();
  WriteViewer({data, "eval-id", "", 1});
  const fs::path viewer = data / "eval-id.view";
  const auto before = test_support::ReadTree(viewer);
  const fs::path damaged = data / "eval-id/00001/frames/f001/depth.npy";
  std::string bytes = ReadFile(damaged);
  bytes[bytes.size() / 2] ^= 1;
  WriteFileAtomic(damaged, bytes);
  EXPECT_THAT(
      [&] {
        WriteViewer({data, "eval-id", "", 1});
      },
      ThrowsMessage<InputError>(
          HasSubstr(damaged.string() + ": sha256 differs from the manifest")));
  EXPECT_EQ(test_support::ReadTree(viewer), before);
  EXPECT_FALSE(fs::exists(viewer / ".data.staging"));
  // nothing is made for a refused first run
  EXPECT_THROW(WriteViewer({data, "eval-id", data / "fresh", 1}), InputError);
  EXPECT_FALSE(fs::exists(data / "fresh"));
}

TEST_F(ViewerTest, ARerunReplacesTheDataWholeAndALeftoverStagingGoes) {
  const fs::path data = Dataset();
  const fs::path viewer = data / "eval-id.view";
  WriteViewer({data, "eval-id", "", 1});
  const auto first = test_support::ReadTree(viewer);
  // a killed run's staging folder and a file the data no longer has
  fs::create_directories(viewer / ".data.staging/scenes");
  WriteFileAtomic(viewer / ".data.staging/scenes/stale.js", "x");
  WriteFileAtomic(viewer / "data/scenes/00007.js", "x");
  WriteViewer({data, "eval-id", "", 2});
  EXPECT_EQ(test_support::ReadTree(viewer), first);  // the same bytes, any thread count
}

TEST_F(ViewerTest, RefusesAnOutInTheDataASplitItLacksAndAHeldFolder) {
  const fs::path data = Dataset();
  EXPECT_THAT(
      [&] {
        WriteViewer({data, "eval-id", data, 1});
      },
      ThrowsMessage<InputError>(HasSubstr("is the dataset root")));
  EXPECT_THAT(
      [&] {
        WriteViewer({data, "eval-id", data / "eval-id/00000/v", 1});
      },
      ThrowsMessage<InputError>(HasSubstr("lies in the folder of split 'eval-id'")));
  EXPECT_THAT(
      [&] {
        WriteViewer({data, "train", "", 1});
      },
      ThrowsMessage<InputError>(HasSubstr("no split 'train' (the dataset has: eval-id)")));
  EXPECT_FALSE(fs::exists(data / "eval-id/00000/v"));
  EXPECT_FALSE(fs::exists(data / "train.view"));
  const WriterLock held(data / "eval-id.view");
  EXPECT_THROW(WriteViewer({data, "eval-id", "", 1}), IoError);
}

}  // namespace
}  // namespace ft::viewer
