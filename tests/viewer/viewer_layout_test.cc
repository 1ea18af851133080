// The names of a viewer folder (viewer/viewer_layout.h), the links' escaping and the form of a
// data script, which the page's loader relies on.
#include "viewer/viewer_layout.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "tests/support/temp_tree.h"

namespace ft::viewer {
namespace {

TEST(ViewerLayoutTest, NamesFollowTheLayout) {
  EXPECT_EQ(DataDir(), "data");
  EXPECT_EQ(DataStagingDir(), ".data.staging");
  EXPECT_EQ(IndexScript(), "index.js");
  EXPECT_EQ(ListPageScript(3), "list/p00003.js");
  EXPECT_EQ(SceneScript("00042"), "scenes/00042.js");
  EXPECT_EQ(FutureScript("00042", 7), "scenes/00042/f007.js");
  EXPECT_EQ(FutureDepthImage("00042", 7), "scenes/00042/f007_depth.png");
  EXPECT_EQ(FutureFlowImage("00042", 63), "scenes/00042/f063_flow.png");
}

TEST(ViewerLayoutTest, LinksEscapeEveryByteAUrlPathCouldMisread) {
  EXPECT_EQ(UrlOf("../eval-id/00000/image.png"), "../eval-id/00000/image.png");
  EXPECT_EQ(UrlOf("../my data/#1/100%/a~b_c.png"), "../my%20data/%231/100%25/a~b_c.png");
  EXPECT_EQ(UrlOf("d\xc3\xa9j\xc3\xa0"), "d%C3%A9j%C3%A0");  // UTF-8, byte by byte
  EXPECT_EQ(UrlOf("a?b&c"), "a%3Fb%26c");
}

TEST(ViewerLayoutTest, TheLeaderboardsLinkFindsTheViewerWhereItIsWrittenByDefault) {
  test_support::TempDir dir("viewer_link");
  const std::filesystem::path data = dir.path() / "my data", board = dir.path() / "board";
  std::filesystem::create_directories(board);
  EXPECT_EQ(DefaultViewerSceneLink(data, "eval-id", "00003", board), "");  // none written
  std::filesystem::create_directories(data / "eval-id.view");
  EXPECT_EQ(DefaultViewerSceneLink(data, "eval-id", "00003", board), "");  // no page yet
  WriteFileAtomic(data / "eval-id.view" / "index.html", "<!DOCTYPE html>");
  EXPECT_EQ(DefaultViewerSceneLink(data, "eval-id", "00003", board),
            "../my%20data/eval-id.view/index.html#scene=00003");
  EXPECT_EQ(DefaultViewerSceneLink(data, "eval-ood", "00003", board), "");
  EXPECT_EQ(SceneAddress("00042"), "#scene=00042");
}

TEST(ViewerLayoutTest, ADataScriptCallsItsFunctionWithTheValue) {
  EXPECT_EQ(DataScript("ftViewer.scene", OrderedJson{{"id", "00001"}, {"seed", "42"}}),
            "ftViewer.scene({\"id\":\"00001\",\"seed\":\"42\"});\n");
  // a name that is not UTF-8 (a mesh file's) still gives a script the page can run
  EXPECT_EQ(DataScript("f", OrderedJson("a\xff")), "f(\"a\xef\xbf\xbd\");\n");
}

}  // namespace
}  // namespace ft::viewer
