#include "reports/point_tracking_table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "benchmarks/tracking/track_score.h"
#include "reports/leaderboard.h"

namespace ft::reports {

namespace {

using benchmarks::SplitScore;
using benchmarks::TrackerScore;

struct Column {
  const char* key;
  const char* title;
  bool moving;
  double (*get)(const metrics::TapVidMetrics&);
};

double OcclusionAccuracy(const metrics::TapVidMetrics& m) { return m.occlusion_accuracy; }
double AverageJaccard(const metrics::TapVidMetrics& m) { return m.average_jaccard; }
double PointsWithin(const metrics::TapVidMetrics& m) { return m.average_pts_within_thresh; }

const Column kColumns[] = {
    {"occlusion_accuracy", "occlusion acc. ↑", false, OcclusionAccuracy},
    {"average_jaccard", "average Jaccard ↑", false, AverageJaccard},
    {"average_pts_within_thresh", "pts within thresh ↑", false, PointsWithin},
    {"occlusion_accuracy", "occlusion acc. (moving) ↑", true, OcclusionAccuracy},
    {"average_jaccard", "average Jaccard (moving) ↑", true, AverageJaccard},
    {"average_pts_within_thresh", "pts within thresh (moving) ↑", true, PointsWithin},
};

// 0.881; n/a for NaN.
std::string Fixed3(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

double Value(const TrackerScore& t, const Column& c) { return c.get(c.moving ? t.moving : t.all); }

// The sentence above the table.
std::string Note(const SplitScore& s) {
  std::ostringstream n;
  const TrackerScore* first = s.trackers.empty() ? nullptr : &s.trackers.front();
  n << "The true videos (" << s.scenes << " scenes x " << s.futures << " futures";
  if (first != nullptr) n << " = " << first->videos << " videos";
  n << "), queries at frame 0 on the " << s.grid_y << " x " << s.grid_x << " grid, frames 1.."
    << s.frames - 1
    << " evaluated; TAP-Vid metrics, thresholds in pixels of a 256 x 256 frame, each the mean "
       "over the videos (docs/tapvid.md).";
  if (first != nullptr) {
    char share[32];
    std::snprintf(share, sizeof share, "%.1f", 100.0 * first->moving_share);
    n << " Moving points (more than 1 px from their frame-0 position at some frame): " << share
      << " % of all points, in " << first->videos_moving << " of the videos.";
  }
  return n.str();
}

}  // namespace

std::string PointTrackingMarkdown(const SplitScore& s) {
  if (s.trackers.empty() && s.trackers_not_run.empty()) return "";
  std::ostringstream md;
  md << "\n### " << s.name << ": point tracking\n\n" << Note(s) << "\n";
  if (!s.trackers.empty()) {
    md << "\n| Tracker |";
    for (const Column& c : kColumns) md << " " << c.title << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < std::size(kColumns); ++i) md << "---:|";
    md << "\n";
    for (const TrackerScore& t : s.trackers) {
      md << "| " << t.name << " |";
      for (const Column& c : kColumns) md << " " << Fixed3(Value(t, c)) << " |";
      md << "\n";
    }
  }
  if (!s.trackers_not_run.empty()) {
    md << "\nNot run on this split:\n";
    for (const std::string& r : s.trackers_not_run) md << "- " << r << "\n";
  }
  return md.str();
}

OrderedJson PointTrackingJson(const SplitScore& s) {
  OrderedJson trackers = OrderedJson::array();
  for (const TrackerScore& t : s.trackers) {
    trackers.push_back({{"tracker", t.name},
                        {"description", t.description},
                        {"external", t.external},
                        {"videos", t.videos},
                        {"videos_moving", t.videos_moving},
                        {"moving_share", t.moving_share},
                        {"seconds", t.seconds},
                        {"all", benchmarks::TapVidJson(t.all)},
                        {"moving", benchmarks::TapVidJson(t.moving)}});
  }
  return {{"trackers", trackers}, {"not_run", s.trackers_not_run}};
}

std::string PointTrackingHtml(const SplitScore& s) {
  if (s.trackers.empty() && s.trackers_not_run.empty()) return "";
  std::ostringstream h;
  h << "<h3>Point tracking</h3>\n<p class=\"note\">" << HtmlEscape(Note(s)) << "</p>\n";
  if (!s.trackers.empty()) {
    h << "<table class=\"tracking\" data-split=\"" << HtmlEscape(s.name)
      << "\">\n<thead><tr><th>Tracker</th>";
    for (const Column& c : kColumns) h << "<th>" << c.title << "</th>";
    h << "</tr></thead>\n<tbody>\n";
    for (const TrackerScore& t : s.trackers) {
      h << "<tr class=\"method\"><td class=\"name\">" << HtmlEscape(t.name) << "</td>";
      for (const Column& c : kColumns) {
        h << "<td data-metric=\"" << c.key << (c.moving ? "_moving" : "") << "\">"
          << Fixed3(Value(t, c)) << "</td>";
      }
      h << "</tr>\n";
    }
    h << "</tbody></table>\n";
  }
  for (const std::string& r : s.trackers_not_run) {
    h << "<p class=\"note\">Not run: " << HtmlEscape(r) << "</p>\n";
  }
  return h.str();
}

}  // namespace ft::reports
