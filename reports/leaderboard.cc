#include "reports/leaderboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "reports/point_tracking_table.h"

namespace ft::reports {
namespace fs = std::filesystem;

using benchmarks::BenchmarkResult;
using benchmarks::MethodScore;
using benchmarks::RunConfig;
using benchmarks::SceneScore;
using benchmarks::SplitScore;

namespace {

// %.9g, empty for NaN (CSV).
std::string Exact(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A number, or null for NaN.
OrderedJson NumberOrNull(double v) { return std::isfinite(v) ? OrderedJson(v) : OrderedJson(); }

// Every column's value (null where it is NaN), with its count where it has one.
OrderedJson MetricsJson(const metrics::MetricSuiteResult& m) {
  OrderedJson j = OrderedJson::object();
  for (const metrics::MetricColumn& c : metrics::MetricColumns()) {
    j[c.key] = NumberOrNull(c.get(m));
    if (c.count != nullptr) j[std::string(c.key) + "_count"] = c.count(m);
  }
  return j;
}

// {"key": [lo, hi], ...} of the per-scene columns, and per column the paired comparison with
// the best non-privileged method ({"best": true} for that method itself).
OrderedJson IntervalsJson(const MethodScore& m) {
  OrderedJson j = OrderedJson::object();
  const std::vector<metrics::MetricColumn>& columns = metrics::MetricColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!columns[i].per_scene) continue;
    const metrics::Interval ci = m.statistics.IntervalOf(i);
    j[columns[i].key] = {NumberOrNull(ci.lo), NumberOrNull(ci.hi)};
  }
  return j;
}

OrderedJson ComparisonsJson(const MethodScore& m) {
  OrderedJson j = OrderedJson::object();
  const std::vector<metrics::MetricColumn>& columns = metrics::MetricColumns();
  const benchmarks::MethodStatistics& st = m.statistics;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (st.IsBest(i)) {
      j[columns[i].key] = {{"best", true}};
    } else if (i < st.comparisons.size() && st.comparisons[i]) {
      const benchmarks::MetricComparison& c = *st.comparisons[i];
      j[columns[i].key] = {{"against", c.against},
                           {"difference", NumberOrNull(c.difference)},
                           {"interval", {NumberOrNull(c.interval.lo), NumberOrNull(c.interval.hi)}},
                           {"resolved", c.resolved}};
    }
  }
  return j;
}

// What a learned method was trained on (null for the others).
OrderedJson TrainedOnJson(const MethodScore& m) {
  if (!m.trained_on) return OrderedJson();
  OrderedJson j = m.trained_on->ToJson();
  j["recorded"] = m.trained_on->recorded;
  return j;
}

// A markdown cell: the value ± the half width of its interval; bold for the best
// non-privileged method and every one not resolved from it.
std::string MarkdownCell(const MethodScore& m, const metrics::MetricColumn& c) {
  const std::size_t i = metrics::ColumnIndex(c);
  std::string cell = FormatMetric(c.get(m.metrics));
  const metrics::Interval ci = m.statistics.IntervalOf(i);
  if (std::isfinite(ci.lo)) cell += " ± " + FormatMetric((ci.hi - ci.lo) / 2);
  return benchmarks::MarkedAsBest(m, i) ? "**" + cell + "**" : cell;
}

std::string MethodLabel(const MethodScore& m) {
  std::string s = m.name;
  if (m.privileged) s += " †";
  if (!m.data_differences.empty()) s += " ‡";
  if (m.floor) s += " (floor)";
  return s;
}

}  // namespace

std::string ClipNote(const RunConfig& c) {
  if (!c.clip_margin) return "Coordinates scored as given (no out-of-frame clamp).";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "Before scoring, every coordinate of predictions and truth is clamped to the frame "
                "extended by %g frame size(s) on every side (the out-of-frame convention).",
                *c.clip_margin);
  return buf;
}

std::string ColumnHeading(const SplitScore& split, const metrics::MetricColumn& column) {
  std::string h = column.title;
  if (column.reference == nullptr) return h;
  // a column read against a reference names the reference's value (the truth's kappa)
  const metrics::MetricColumn* ref = metrics::FindMetricColumn(column.reference);
  const double v =
      split.methods.empty() || ref == nullptr ? NAN : ref->get(split.methods.front().metrics);
  return h + " (GT " + FormatMetric(v) + ")";
}

std::string LeaderboardCsvHeader() {
  std::string h = "split,method";
  for (const metrics::MetricColumn& c : metrics::MetricColumns()) {
    h += std::string(",") + c.key;
    if (c.per_scene) h += std::string(",") + c.key + "_lo," + c.key + "_hi";
  }
  return h + ",data_differences";
}

std::string DataNote(const MethodScore& m) {
  return "trained on other data than it is evaluated on (" +
         dataset::JoinDifferences(m.data_differences) + ")";
}

std::vector<fs::path> LeaderboardFiles(const fs::path& out) {
  return {out / "leaderboard.md", out / "leaderboard.csv", out / "leaderboard.json",
          out / "leaderboard.html"};
}

std::string FormatMetric(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 1000) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else if (a >= 100) {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  } else if (a >= 1 || a == 0) {
    std::snprintf(buf, sizeof buf, "%.2f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  }
  return buf;
}

std::string LeaderboardMarkdown(const Report& report) {
  std::ostringstream md;
  const BenchmarkResult& r = report.result;
  const RunConfig& c = r.config;
  md << "# " << report.options.title << "\n\n";
  md << "Data `" << c.data.string() << "`, K = " << c.samples << " samples per scene, seed "
     << c.seed << ", FVMD features `" << c.fvmd_accel << "`. futuretracks "
     << r.versions.value("futuretracks", "?") << " (commit "
     << r.versions.value("git_commit", "unknown").substr(0, 12) << "); run took "
     << FormatDuration(r.seconds) << " (" << r.computed << " predictions computed, " << r.reused
     << " reused).\n";
  for (const SplitScore& s : r.splits) {
    md << "\n## " << s.name << "\n\n"
       << s.scenes << " scenes x " << s.futures << " true futures, T = " << s.frames << ", "
       << s.grid_y << " x " << s.grid_x << " query grid, preset " << s.preset << ", simulated with "
       << s.engine << ".\n\n";
    const std::vector<const metrics::MetricColumn*> columns = metrics::TableColumns();
    md << "| Method |";
    for (const metrics::MetricColumn* c : columns) md << " " << ColumnHeading(s, *c) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i) md << "---:|";
    md << "\n";
    for (const MethodScore& m : s.methods) {
      md << "| " << MethodLabel(m) << " |";
      for (const metrics::MetricColumn* c : columns) md << " " << MarkdownCell(m, *c) << " |";
      md << "\n";
    }
    for (const MethodScore& m : s.methods) {
      if (!m.data_differences.empty()) md << "\n‡ " << m.name << ": " << DataNote(m) << "\n";
    }
    if (!s.methods_not_run.empty()) {
      md << "\nNot run on this split:\n";
      for (const std::string& n : s.methods_not_run) md << "- " << n << "\n";
    }
    md << PointTrackingMarkdown(s);
  }
  md << "\n† privileged: reads the true scene (scene.json), so it is a reference, not a "
        "forecaster. (floor): oracle-resim with the data's own engine samples the true "
        "distribution of futures — the ground-truth-vs-ground-truth floor every method is read "
        "against.\n\n"
        "MSE metrics in squared pixels at the data's resolution, LRTL and the energy distance in "
        "pixels, kappa (sample variance, squared pixels) is compared with the ground truth's "
        "(GT). Each value ± the half width of its 95 % interval (bootstrap over scenes). Bold: "
        "the best non-privileged method of the column and every method whose difference from it "
        "is not resolved at 95 % (paired bootstrap). ‡: a learned method whose checkpoint was "
        "trained on data of another generator version or setting than the split's (the note "
        "under its table says which). "
     << ClipNote(c) << " Definitions: docs/metrics.md.\n";
  const bool tracked = std::any_of(r.splits.begin(), r.splits.end(), [](const SplitScore& s) {
    return std::any_of(s.methods.begin(), s.methods.end(),
                       [](const MethodScore& m) { return m.name.rfind("tracked-gt:", 0) == 0; });
  });
  if (tracked) {
    md << "\ntracked-gt:<name>: the true futures as the external tracker <name> tracked them on "
          "their videos, scored as K samples: what measuring through that tracker costs, read "
          "against the floor row (ground truth vs ground truth). docs/tapvid.md.\n";
  }
  if (!r.skipped.empty()) {
    md << "\nNot run:\n";
    for (const std::string& s : r.skipped) md << "- " << s << "\n";
  }
  return md.str();
}

std::string LeaderboardCsv(const Report& report) {
  const BenchmarkResult& r = report.result;
  std::ostringstream csv;
  csv << LeaderboardCsvHeader() << "\n";
  for (const SplitScore& s : r.splits) {
    for (const MethodScore& m : s.methods) {
      csv << s.name << "," << m.name;
      const std::vector<metrics::MetricColumn>& columns = metrics::MetricColumns();
      for (std::size_t i = 0; i < columns.size(); ++i) {
        csv << "," << Exact(columns[i].get(m.metrics));
        if (!columns[i].per_scene) continue;
        const metrics::Interval ci = m.statistics.IntervalOf(i);
        csv << "," << Exact(ci.lo) << "," << Exact(ci.hi);
      }
      csv << "," << dataset::JoinDifferences(m.data_differences) << "\n";
    }
  }
  return csv.str();
}

OrderedJson LeaderboardJson(const Report& report) {
  const BenchmarkResult& r = report.result;
  OrderedJson j;
  j["format"] = "futuretracks-leaderboard";
  j["format_version"] = 1;
  j["title"] = report.options.title;
  j["config"] = ConfigJson(report);
  j["versions"] = r.versions;
  j["timings"] = {{"total_seconds", r.seconds},
                  {"predictions_computed", r.computed},
                  {"predictions_reused", r.reused}};
  j["skipped"] = r.skipped;
  j["statistics"] = {
      {"intervals", "percentile bootstrap over the scenes of a split"},
      {"resamples", metrics::kBootstrapResamples},
      {"seed", metrics::kBootstrapSeed},
      {"level", metrics::kBootstrapLevel},
      {"clip_margin", r.config.clip_margin ? OrderedJson(*r.config.clip_margin) : OrderedJson()}};
  OrderedJson splits = OrderedJson::array();
  for (const SplitScore& s : r.splits) {
    OrderedJson sj = {{"name", s.name},
                      {"engine", s.engine},
                      {"preset", s.preset},
                      {"scenes", s.scenes},
                      {"futures", s.futures},
                      {"frames", s.frames},
                      {"grid", {s.grid_y, s.grid_x}}};
    OrderedJson methods = OrderedJson::array();
    for (const MethodScore& m : s.methods) {
      OrderedJson scenes = OrderedJson::array();
      for (const SceneScore& sc : m.scenes) {
        scenes.push_back({{"scene", sc.id},
                          {"metrics", MetricsJson(sc.metrics)},
                          {"predict_seconds", sc.predict_seconds},
                          {"cached", sc.cached}});
      }
      methods.push_back({{"method", m.name},
                         {"spec", m.spec},
                         {"description", m.description},
                         {"privileged", m.privileged},
                         {"floor", m.floor},
                         {"metrics", MetricsJson(m.metrics)},
                         {"intervals", IntervalsJson(m)},
                         {"comparisons", ComparisonsJson(m)},
                         {"trained_on", TrainedOnJson(m)},
                         {"data_differences", m.data_differences},
                         {"timings",
                          {{"predict_seconds", m.predict_seconds},
                           {"score_seconds", m.score_seconds},
                           {"cached_scenes", m.cached_scenes}}},
                         {"scenes", scenes}});
    }
    sj["methods"] = methods;
    // only when a method could not run here, so that other leaderboards keep their bytes
    if (!s.methods_not_run.empty()) sj["methods_not_run"] = s.methods_not_run;
    sj["point_tracking"] = PointTrackingJson(s);
    splits.push_back(sj);
  }
  j["splits"] = splits;
  return j;
}

void RemoveLeaderboard(const fs::path& out) {
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;
  for (const fs::path& f : LeaderboardFiles(out)) {
    fs::remove(f, ec);
    if (ec) throw IoError("cannot remove the stale '" + f.string() + "': " + ec.message());
  }
}

void WriteLeaderboard(const Report& report, const fs::path& out) {
  const std::vector<fs::path> files = LeaderboardFiles(out);
  const std::string contents[] = {LeaderboardMarkdown(report), LeaderboardCsv(report),
                                  LeaderboardJson(report).dump(2) + "\n", LeaderboardHtml(report)};

  // every file complete under a temporary name first, then the renames
  std::vector<fs::path> temps;
  try {
    for (std::size_t i = 0; i < files.size(); ++i) {
      temps.push_back(TemporarySibling(files[i]));
      WriteFileAtomic(temps.back(), contents[i]);
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::error_code ec;
      fs::rename(temps[i], files[i], ec);
      if (ec) {
        throw IoError("cannot rename '" + temps[i].string() + "' to '" + files[i].string() +
                      "': " + ec.message());
      }
    }
  } catch (...) {
    std::error_code ec;
    for (const fs::path& t : temps) fs::remove(t, ec);
    for (const fs::path& f : files) fs::remove(f, ec);  // none left claiming success
    throw;
  }
}

}  // namespace ft::reports
