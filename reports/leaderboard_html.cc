// leaderboard.html: one self-contained page (no external resources, no scripts): the tables,
// a bar chart per metric (inline SVG) and sampled trajectories over frame 0 (inline PNG as a
// CSS background, tracks as inline SVG paths coloured blue -> purple -> pink with time).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/progress.h"
#include "reports/leaderboard.h"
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

struct MetricColumn {
  const char* key;
  const char* title;
  double (*get)(const metrics::MetricSuiteResult&);
};

const MetricColumn kColumns[] = {
    {"fvmd", "FVMD ↓", [](const metrics::MetricSuiteResult& m) { return m.fvmd; }},
    {"fvmd_s", "FVMD(S) ↓", [](const metrics::MetricSuiteResult& m) { return m.fvmd_s; }},
    {"best_of_k", "Best-of-K ↓", [](const metrics::MetricSuiteResult& m) { return m.best_of_k; }},
    {"lrtl", "LRTL ↓", [](const metrics::MetricSuiteResult& m) { return Lrtl(m); }},
    {"mse_min", "MSE min ↓", [](const metrics::MetricSuiteResult& m) { return m.mse_min; }},
    {"mse_mean", "MSE mean ↓", [](const metrics::MetricSuiteResult& m) { return m.mse_mean; }},
    {"mse_meant", "MSE meanT ↓", [](const metrics::MetricSuiteResult& m) { return m.mse_meant; }},
    {"kappa", "kappa", [](const metrics::MetricSuiteResult& m) { return m.kappa; }},
};

std::string RowClass(const MethodScore& m) {
  std::string c = m.privileged ? "privileged" : "method";
  if (m.floor) c += " floor";
  return c;
}

std::string Badges(const MethodScore& m) {
  std::string b;
  if (m.privileged)
    b += " <span class=\"badge priv\" title=\"reads the true scene\">privileged</span>";
  if (m.floor)
    b += " <span class=\"badge floor\" title=\"ground-truth-vs-ground-truth\">floor</span>";
  return b;
}

void Table(const SplitScore& s, std::ostringstream& h) {
  h << "<table class=\"leaderboard\" data-split=\"" << Escape(s.name)
    << "\">\n<thead><tr><th>Method</th>";
  for (const auto& c : kColumns) h << "<th>" << c.title << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (const MethodScore& m : s.methods) {
    h << "<tr class=\"" << RowClass(m) << "\"><td class=\"name\">" << Escape(m.name) << Badges(m)
      << "</td>";
    for (const auto& c : kColumns) {
      h << "<td data-metric=\"" << c.key << "\">" << FormatMetric(c.get(m.metrics)) << "</td>";
    }
    h << "</tr>\n";
  }
  const double kappa_gt = s.methods.empty() ? NAN : s.methods.front().metrics.kappa_gt;
  h << "</tbody></table>\n<p class=\"note\">kappa of the ground truth: " << FormatMetric(kappa_gt)
    << " px². MSE in px², LRTL in px.</p>\n";
}

// A horizontal bar chart of one metric over the methods.
void Chart(const SplitScore& s, const MetricColumn& c, std::ostringstream& h) {
  const int bar = 18, gap = 6, label_w = 170, plot_w = 220, value_w = 70;
  const int height = 28 + static_cast<int>(s.methods.size()) * (bar + gap);
  const int width = label_w + plot_w + value_w;
  // kappa is read against the ground truth's: drawn as a dashed reference line
  const bool kappa = std::string(c.key) == "kappa";
  const double reference = kappa && !s.methods.empty() ? s.methods.front().metrics.kappa_gt : NAN;
  double max = std::isfinite(reference) ? reference : 0.0;
  for (const MethodScore& m : s.methods) {
    const double v = c.get(m.metrics);
    if (std::isfinite(v)) max = std::max(max, std::fabs(v));
  }
  h << "<svg class=\"chart\" data-metric=\"" << c.key
    << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" role=\"img\" aria-label=\"" << c.key
    << "\">\n<text x=\"0\" y=\"16\" class=\"ctitle\">" << c.title << "</text>\n";
  int y = 28;
  for (const MethodScore& m : s.methods) {
    const double v = c.get(m.metrics);
    const double len = (std::isfinite(v) && max > 0) ? std::max(0.0, v) / max * plot_w : 0.0;
    const char* fill = m.floor ? "#2a9d8f" : m.privileged ? "#8d99ae" : "#5b5bd6";
    char len_s[32];
    std::snprintf(len_s, sizeof len_s, "%.1f", std::max(len, 1.0));
    h << "<text x=\"" << label_w - 6 << "\" y=\"" << y + 13 << "\" text-anchor=\"end\">"
      << Escape(m.name) << "</text><rect x=\"" << label_w << "\" y=\"" << y << "\" width=\""
      << len_s << "\" height=\"" << bar << "\" fill=\"" << fill << "\"/><text x=\""
      << label_w + len + 4 << "\" y=\"" << y + 13 << "\">" << FormatMetric(v) << "</text>\n";
    y += bar + gap;
  }
  if (std::isfinite(reference) && max > 0) {
    const double x = label_w + reference / max * plot_w;
    h << "<line class=\"reference\" x1=\"" << x << "\" y1=\"24\" x2=\"" << x << "\" y2=\"" << y
      << "\" stroke=\"#e76f51\" stroke-dasharray=\"4 3\"/><text x=\"" << x + 3 << "\" y=\"" << 24
      << "\" fill=\"#e76f51\">ground truth " << FormatMetric(reference) << "</text>\n";
  }
  h << "</svg>\n";
}

// Tracks over frame 0: one path per time step, holding that step's segment of every track.
void Trajectories(const ScenePicture& p, const TrackPicture& tracks, const std::string& css,
                  const std::string& caption, std::ostringstream& h) {
  const int show = 192;  // displayed size (px)
  h << "<figure class=\"traj\"><div class=\"frame " << css << "\" style=\"width:" << show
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
  h << "</svg></div><figcaption>" << Escape(caption) << "</figcaption></figure>\n";
}

}  // namespace

std::string LeaderboardHtml(const Report& report) {
  std::ostringstream h;
  const BenchmarkResult& r = report.result;
  const RunConfig& c = r.config;
  const std::string& title = report.options.title;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << Escape(title)
    << "</title>\n<style>\n"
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
       ".badge.priv{background:#e0e0e8}.badge.floor{background:#bfe8df}\n"
       ".charts{display:flex;flex-wrap:wrap;gap:12px 28px;margin:12px 0}\n"
       "svg.chart text{font-size:12px;fill:#333}svg.chart "
       "text.ctitle{font-weight:600;font-size:13px}\n"
       ".pictures{display:grid;gap:6px 8px;margin:12px 0}\n"
       "figure.traj{margin:0}figure.traj figcaption{font-size:11px;color:#444;text-align:center}\n"
       ".frame{background-size:100% 100%;image-rendering:auto}\n"
       "svg.traj path{fill:none;stroke-width:1.6;stroke-linecap:round}\n"
       ".legend{display:inline-block;width:160px;height:10px;vertical-align:middle;"
       "background:linear-gradient(90deg,#2850e6,#8c28c8,#ff69b4)}\n"
       ".note{color:#555;font-size:13px}\n";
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
       "data's own engine (ground truth vs ground truth) — every method is read against it.</p>\n";

  for (std::size_t s = 0; s < r.splits.size(); ++s) {
    const SplitScore& split = r.splits[s];
    h << "<section class=\"split\" id=\"split-" << Escape(split.name) << "\">\n<h2>"
      << Escape(split.name) << "</h2>\n<p class=\"note\">" << split.scenes << " scenes x "
      << split.futures << " true futures, T = " << split.frames << ", " << split.grid_y << " x "
      << split.grid_x << " grid, preset " << Escape(split.preset) << ", simulated with "
      << Escape(split.engine) << ".</p>\n";
    Table(split, h);
    h << "<div class=\"charts\">\n";
    for (const auto& col : kColumns) Chart(split, col, h);
    h << "</div>\n" << PointTrackingHtml(split);

    const std::vector<ScenePicture>& pictures = report.pictures[s];
    if (!pictures.empty()) {
      h << "<h3>Sampled trajectories (sample 0) over frame 0</h3>\n<p class=\"note\">Time: "
        << "<span class=\"legend\"></span> frame 0 → " << split.frames - 1 << ".</p>\n";
      h << "<div class=\"pictures\" style=\"grid-template-columns:repeat("
        << split.methods.size() + 1 << ",max-content)\">\n";
      for (std::size_t i = 0; i < pictures.size(); ++i) {
        const ScenePicture& p = pictures[i];
        Trajectories(p, p.truth, css[s][i], "scene " + p.id + ": ground truth", h);
        for (std::size_t m = 0; m < p.methods.size() && m < split.methods.size(); ++m) {
          Trajectories(p, p.methods[m], css[s][i], "scene " + p.id + ": " + split.methods[m].name,
                       h);
        }
      }
      h << "</div>\n";
    }
    h << "</section>\n";
  }
  if (!r.skipped.empty()) {
    h << "<h2>Not run</h2><ul>\n";
    for (const std::string& s : r.skipped) h << "<li>" << Escape(s) << "</li>\n";
    h << "</ul>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace ft::reports
