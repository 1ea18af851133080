// leaderboard.html: one self-contained page (no external resources): the tables with their
// 95 % intervals, sortable by a click on a column (a small inline script; the rows are
// written sorted by the headline metric, privileged rows in a body of their own), a bar chart
// per metric (inline SVG, metric_chart.h) and sampled trajectories over frame 0 (inline PNG as
// a CSS background, tracks as inline SVG paths coloured blue -> purple -> pink with time), one
// wrapping row of pictures per scene.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "core/base64.h"
#include "core/progress.h"
#include "reports/leaderboard.h"
#include "reports/metric_chart.h"
#include "reports/point_tracking_table.h"

namespace ft::reports {

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

using benchmarks::BenchmarkResult;
using benchmarks::MethodScore;
using benchmarks::RunConfig;
using benchmarks::SplitScore;

std::string Escape(const std::string& s) { return HtmlEscape(s); }

// The time colour at s in [0, 1]: blue -> purple -> pink, as "#rrggbb".
std::string TimeColour(double s) {
  const double blue[3] = {40, 80, 230}, purple[3] = {140, 40, 200}, pink[3] = {255, 105, 180};
  const double* a = s < 0.5 ? blue : purple;
  const double* b = s < 0.5 ? purple : pink;
  const double u = s < 0.5 ? s * 2 : (s - 0.5) * 2;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(a[0] + (b[0] - a[0]) * u),
                static_cast<int>(a[1] + (b[1] - a[1]) * u),
                static_cast<int>(a[2] + (b[2] - a[2]) * u));
  return buf;
}

using metrics::MetricColumn;

// Sorting the tables by a click on a column heading (again: the other direction), each body
// on its own so that the privileged rows stay apart; "#sort=<key>" in the address sorts every
// table by that column on load. It also records on <html> whether the page is wider than the
// window (data-overflow), which the browser test reads.
constexpr const char* kSortScript = R"js((function () {
  function sortBy(table, key, dir) {
    var heads = Array.prototype.slice.call(table.tHead.rows[0].cells);
    var col = heads.findIndex(function (th) { return th.dataset.sort === key; });
    if (col < 0) return;
    Array.prototype.forEach.call(table.tBodies, function (body) {
      var rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = a.cells[col].dataset.value, y = b.cells[col].dataset.value;
        if (x === '' || y === '') return (x === '') - (y === '');
        return dir * (parseFloat(x) - parseFloat(y));
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
    heads.forEach(function (th) { th.classList.toggle('sorted', th.dataset.sort === key); });
    table.dataset.sortedBy = key;
    table.dataset.sortDir = dir > 0 ? 'asc' : 'desc';
  }
  var tables = document.querySelectorAll('table.leaderboard');
  Array.prototype.forEach.call(tables, function (t) {
    t.tHead.addEventListener('click', function (e) {
      var th = e.target.closest('th[data-sort]');
      if (!th) return;
      var again = t.dataset.sortedBy === th.dataset.sort && t.dataset.sortDir === 'asc';
      sortBy(t, th.dataset.sort, again ? -1 : 1);
    });
  });
  var asked = /sort=([a-z_]+)/.exec(location.hash);
  if (asked) Array.prototype.forEach.call(tables, function (t) { sortBy(t, asked[1], 1); });
  function fit() {
    var d = document.documentElement;
    d.dataset.overflow = d.scrollWidth > d.clientWidth ? 'yes' : 'no';
  }
  fit();
  window.addEventListener('resize', fit);
})();
)js";

std::string RowClass(const MethodScore& m) {
  std::string c = m.privileged ? "privileged" : "method";
  if (m.floor) c += " floor";
  return c;
}

std::string Badges(const MethodScore& m) {
  std::string b;
  if (!m.data_differences.empty()) {
    b += " <span class=\"badge stale\" title=\"" + HtmlEscape(DataNote(m)) +
         "\">other training data</span>";
  }
  if (m.privileged)
    b += " <span class=\"badge priv\" title=\"reads the true scene\">privileged</span>";
  if (m.floor)
    b += " <span class=\"badge floor\" title=\"ground-truth-vs-ground-truth\">floor</span>";
  return b;
}

// The rows in display order: the non-privileged methods, then the privileged ones, each by
// the headline metric (lower first, unknown values last, ties in registry order).
std::vector<std::size_t> DisplayOrder(const SplitScore& s) {
  std::vector<std::size_t> order(s.methods.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const MetricColumn& headline = metrics::HeadlineColumn();
  const auto key = [&](std::size_t i) {
    const double v = metrics::RankingFigure(headline, s.methods[i].metrics);
    return std::make_tuple(s.methods[i].privileged, !std::isfinite(v), std::isfinite(v) ? v : 0.0);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

// A number for the sort script: %.17g, or empty (sorted last) for NaN.
std::string SortValue(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One metric cell: the value, its interval's half width below, a mark where it is the best
// non-privileged value or not resolved from it.
void Cell(const MethodScore& m, const MetricColumn& c, std::ostringstream& h) {
  const std::size_t i = metrics::ColumnIndex(c);
  const bool best = m.statistics.IsBest(i);
  const bool tied = !best && benchmarks::MarkedAsBest(m, i);
  h << "<td data-metric=\"" << c.key << "\" data-value=\""
    << SortValue(metrics::RankingFigure(c, m.metrics)) << "\""
    << (best   ? " class=\"best\""
        : tied ? " class=\"tied\""
               : "")
    << ">" << FormatMetric(c.get(m.metrics));
  const metrics::Interval ci = m.statistics.IntervalOf(i);
  if (std::isfinite(ci.lo)) {
    h << "<br><span class=\"ci\" title=\"95 % interval [" << FormatMetric(ci.lo) << ", "
      << FormatMetric(ci.hi) << "]\">± " << FormatMetric((ci.hi - ci.lo) / 2) << "</span>";
  }
  h << "</td>";
}

void Table(const SplitScore& s, const std::vector<std::size_t>& order, std::ostringstream& h) {
  const std::vector<const MetricColumn*> columns = metrics::TableColumns();
  h << "<table class=\"leaderboard\" data-split=\"" << Escape(s.name) << "\" data-sorted-by=\""
    << metrics::HeadlineColumn().key << "\" data-sort-dir=\"asc\">\n<thead><tr><th>Method</th>";
  for (const MetricColumn* c : columns) {
    h << "<th data-sort=\"" << c->key << "\" title=\"click to sort\""
      << (c == &metrics::HeadlineColumn() ? " class=\"sorted\"" : "") << ">" << c->title << "</th>";
  }
  h << "</tr></thead>\n";
  bool privileged_body = false;
  h << "<tbody class=\"methods\">\n";
  for (std::size_t i : order) {
    const MethodScore& m = s.methods[i];
    if (m.privileged && !privileged_body) {
      h << "</tbody>\n<tbody class=\"references\">\n";
      privileged_body = true;
    }
    h << "<tr class=\"" << RowClass(m) << "\"><td class=\"name\">" << Escape(m.name) << Badges(m)
      << "</td>";
    for (const MetricColumn* c : columns) Cell(m, *c, h);
    h << "</tr>\n";
  }
  const MetricColumn* ref = metrics::FindMetricColumn("kappa_gt");
  const double kappa_gt = s.methods.empty() ? NAN : ref->get(s.methods.front().metrics);
  h << "</tbody></table>\n";
  for (const MethodScore& m : s.methods) {
    if (!m.data_differences.empty()) {
      h << "<p class=\"note stale\">" << Escape(m.name) << ": " << Escape(DataNote(m)) << "</p>\n";
    }
  }
  h << "<p class=\"note\">kappa of the ground truth: " << FormatMetric(kappa_gt)
    << " px². MSE in px², LRTL and energy distance in px. Below each value: the half width of its "
       "95 % interval (bootstrap over scenes). <b>Bold</b>: the best non-privileged method; "
       "<u>underlined</u>: not resolved from it at 95 % (paired bootstrap). Rows are sorted by "
    << metrics::HeadlineColumn().title << "; click a column to sort by it.</p>\n";
}

// Tracks over frame 0: one path per time step, holding that step's segment of every track. The
// picture is a link to the scene's page in the viewer, where one was written.
void Trajectories(const ScenePicture& p, const TrackPicture& tracks, const std::string& css,
                  const std::string& caption, std::ostringstream& h) {
  const int show = 192;  // displayed size (px)
  h << "<figure class=\"traj\">";
  if (!p.viewer_link.empty()) {
    h << "<a class=\"view\" href=\"" << Escape(p.viewer_link) << "\" title=\"scene " << Escape(p.id)
      << " in the viewer\">";
  }
  h << "<div class=\"frame " << css << "\" style=\"width:" << show
    << "px;height:" << show * p.height / std::max(1, p.width) << "px\">"
    << "<svg class=\"traj\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << p.width << " "
    << p.height << "\" width=\"100%\" height=\"100%\" preserveAspectRatio=\"none\">";
  const int n = p.points;
  for (int t = 1; t < p.frames; ++t) {
    std::ostringstream d;
    d.setf(std::ios::fixed);
    d.precision(1);
    for (int i = 0; i < n; ++i) {
      const float* a = &tracks.xy[(static_cast<std::size_t>(t - 1) * n + i) * 2];
      const float* b = &tracks.xy[(static_cast<std::size_t>(t) * n + i) * 2];
      d << "M" << a[0] << " " << a[1] << "L" << b[0] << " " << b[1];
    }
    h << "<path d=\"" << d.str() << "\" stroke=\""
      << TimeColour((t - 1.0) / std::max(1, p.frames - 2)) << "\"/>";
  }
  h << "</svg></div>" << (p.viewer_link.empty() ? "" : "</a>") << "<figcaption>" << Escape(caption)
    << "</figcaption></figure>\n";
}

// What the pictures link to: the split's viewer, or the command that writes one.
std::string ViewerNote(const RunConfig& c, const std::string& split, const ScenePicture& p) {
  if (!p.viewer_link.empty()) return "A picture opens its scene in the split's viewer.";
  return "<code>generate-dataset view " + Escape(c.data.string()) + " --split " + Escape(split) +
         "</code> writes a viewer of every scene, to which these pictures then link.";
}

// The page's style sheet.
constexpr const char kStyle[] =
    "body{font-family:system-ui,-apple-system,Segoe "
    "UI,Roboto,sans-serif;margin:24px;color:#222;max-width:1400px}\n"
    "table.leaderboard{border-collapse:collapse;margin:8px 0}\n"
    "table.leaderboard th,table.leaderboard td{border-bottom:1px solid #ddd;padding:4px "
    "10px;text-align:right}\n"
    "table.leaderboard th:first-child,table.leaderboard td.name{text-align:left}\n"
    "table.leaderboard thead th{background:#f3f3f7}\n"
    "tr.privileged td{color:#555;font-style:italic}\n"
    "tr.floor td{background:#e8f6f3}\n"
    ".badge{font-size:11px;border-radius:3px;padding:1px "
    "4px;margin-left:4px;font-style:normal}\n"
    ".badge.priv{background:#e0e0e8}.badge.floor{background:#bfe8df}"
    ".badge.stale{background:#f6d8b8}\n"
    ".charts{display:flex;flex-wrap:wrap;gap:12px 28px;margin:12px 0}\n"
    "svg.chart text{font-size:12px;fill:#333}svg.chart "
    "text.ctitle{font-weight:600;font-size:13px}\n"
    ".pictures{display:flex;flex-wrap:wrap;gap:6px 8px;margin:6px 0 14px}\n"
    "table.leaderboard th[data-sort]{cursor:pointer}"
    "table.leaderboard th.sorted{background:#e2e2ee}\n"
    "table.leaderboard tbody.references{border-top:2px solid #999}\n"
    "td.best{font-weight:700}td.tied{text-decoration:underline}\n"
    "table.leaderboard td{white-space:nowrap}\n"
    "span.ci{font-size:11px;color:#666;font-weight:400}\n"
    "svg.chart text.axis{font-size:10px;fill:#777}\n"
    "figure.traj{margin:0}figure.traj figcaption{font-size:11px;color:#444;text-align:center}\n"
    "figure.traj a.view{display:block}\n"
    ".frame{background-size:100% 100%;image-rendering:auto}\n"
    "svg.traj path{fill:none;stroke-width:1.6;stroke-linecap:round}\n"
    ".legend{display:inline-block;width:160px;height:10px;vertical-align:middle;"
    "background:linear-gradient(90deg,#2850e6,#8c28c8,#ff69b4)}\n"
    ".note{color:#555;font-size:13px}\n";

// One split's section: its table, the methods not run, the charts, the point-tracking table and
// the pictures, whose frames are the CSS classes `css`.
void SplitSection(const Report& report, std::size_t s, const std::vector<std::string>& css,
                  std::ostringstream& h) {
  const RunConfig& c = report.result.config;
  const SplitScore& split = report.result.splits[s];
  h << "<section class=\"split\" id=\"split-" << Escape(split.name) << "\">\n<h2>"
    << Escape(split.name) << "</h2>\n<p class=\"note\">" << split.scenes << " scenes x "
    << split.futures << " true futures, T = " << split.frames << ", " << split.grid_y << " x "
    << split.grid_x << " grid, preset " << Escape(split.preset) << ", simulated with "
    << Escape(split.engine) << ".</p>\n";
  const std::vector<std::size_t> order = DisplayOrder(split);
  Table(split, order, h);
  for (const std::string& n : split.methods_not_run) {
    h << "<p class=\"note not-run\">Not run on this split: " << Escape(n) << "</p>\n";
  }
  h << "<div class=\"charts\">\n";
  for (const MetricColumn* col : metrics::TableColumns()) h << MetricChart(split, *col, order);
  h << "</div>\n" << PointTrackingHtml(split);

  const std::vector<ScenePicture>& pictures = report.pictures[s];
  if (!pictures.empty()) {
    h << "<h3>Sampled trajectories (sample 0) over frame 0</h3>\n<p class=\"note\">Time: "
      << "<span class=\"legend\"></span> frame 0 → " << split.frames - 1 << ". "
      << ViewerNote(c, split.name, pictures.front()) << "</p>\n";
    // one wrapping row per scene: the truth, then the methods in table order
    for (std::size_t i = 0; i < pictures.size(); ++i) {
      const ScenePicture& p = pictures[i];
      h << "<div class=\"pictures\" data-scene=\"" << Escape(p.id) << "\">\n";
      Trajectories(p, p.truth, css[i], "scene " + p.id + ": ground truth", h);
      for (std::size_t m : order) {
        if (m >= p.methods.size()) continue;
        Trajectories(p, p.methods[m], css[i], "scene " + p.id + ": " + split.methods[m].name, h);
      }
      h << "</div>\n";
    }
  }
  h << "</section>\n";
}

}  // namespace

std::string LeaderboardHtml(const Report& report) {
  std::ostringstream h;
  const BenchmarkResult& r = report.result;
  const RunConfig& c = r.config;
  const std::string& title = report.options.title;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << Escape(title)
    << "</title>\n<style>\n"
    << kStyle;
  // frame 0 of each pictured scene, once, as a CSS background
  int css_index = 0;
  std::vector<std::vector<std::string>> css(r.splits.size());
  for (std::size_t s = 0; s < r.splits.size(); ++s) {
    for (const ScenePicture& p : report.pictures[s]) {
      const std::string name = "f" + std::to_string(css_index++);
      h << "." << name << "{background-image:url(data:image/png;base64," << Base64(p.image_png)
        << ")}\n";
      css[s].push_back(name);
    }
  }
  h << "</style></head><body>\n<h1>" << Escape(title) << "</h1>\n";
  h << "<p class=\"note\">Data <code>" << Escape(c.data.string()) << "</code>, K = " << c.samples
    << " samples per scene, seed " << c.seed << ", FVMD features <code>" << Escape(c.fvmd_accel)
    << "</code>; futuretracks " << Escape(r.versions.value("futuretracks", "?"))
    << ", commit <code>" << Escape(r.versions.value("git_commit", "unknown").substr(0, 12))
    << "</code>; run took " << FormatDuration(r.seconds)
    << ". <span class=\"badge priv\">privileged</span> rows read the "
    << "true scene; the <span class=\"badge floor\">floor</span> row re-simulates it with the "
       "data's own engine (ground truth vs ground truth) — every method is read against it. "
    << Escape(ClipNote(c)) << "</p>\n";
  for (std::size_t s = 0; s < r.splits.size(); ++s) SplitSection(report, s, css[s], h);
  if (!r.skipped.empty()) {
    h << "<h2>Not run</h2><ul>\n";
    for (const std::string& s : r.skipped) h << "<li>" << Escape(s) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<script>\n" << kSortScript << "</script>\n</body></html>\n";
  return h.str();
}

}  // namespace ft::reports
