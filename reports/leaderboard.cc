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

OrderedJson MetricsJson(const metrics::MetricSuiteResult& m) {
  const auto num = [](double v) { return std::isfinite(v) ? OrderedJson(v) : OrderedJson(); };
  return {{"fvmd", num(m.fvmd)},           {"fvmd_s", num(m.fvmd_s)},
          {"best_of_k", num(m.best_of_k)}, {"mse_min", num(m.mse_min)},
          {"mse_mean", num(m.mse_mean)},   {"mse_meant", num(m.mse_meant)},
          {"lrtl", num(Lrtl(m))},          {"lrtl_count", m.lrtl_count},
          {"kappa", num(m.kappa)},         {"kappa_gt", num(m.kappa_gt)}};
}

std::string MethodLabel(const MethodScore& m) {
  std::string s = m.name;
  if (m.privileged) s += " †";
  if (m.floor) s += " (floor)";
  return s;
}

}  // namespace

double Lrtl(const metrics::MetricSuiteResult& m) {
  return m.lrtl.has_value() ? *m.lrtl : std::numeric_limits<double>::quiet_NaN();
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

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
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
    const double kappa_gt = s.methods.empty() ? NAN : s.methods.front().metrics.kappa_gt;
    md << "| Method | FVMD ↓ | FVMD(S) ↓ | Best-of-K ↓ | LRTL ↓ | MSE min ↓ | MSE mean ↓ | "
          "MSE meanT ↓ | kappa (GT "
       << FormatMetric(kappa_gt) << ") |\n";
    md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MethodScore& m : s.methods) {
      const auto& x = m.metrics;
      md << "| " << MethodLabel(m) << " | " << FormatMetric(x.fvmd) << " | "
         << FormatMetric(x.fvmd_s) << " | " << FormatMetric(x.best_of_k) << " | "
         << FormatMetric(Lrtl(x)) << " | " << FormatMetric(x.mse_min) << " | "
         << FormatMetric(x.mse_mean) << " | " << FormatMetric(x.mse_meant) << " | "
         << FormatMetric(x.kappa) << " |\n";
    }
    md << PointTrackingMarkdown(s);
  }
  md << "\n† privileged: reads the true scene (scene.json), so it is a reference, not a "
        "forecaster. (floor): oracle-resim with the data's own engine samples the true "
        "distribution of futures — the ground-truth-vs-ground-truth floor every method is read "
        "against.\n\n"
        "MSE metrics in squared pixels at the data's resolution, LRTL in pixels, kappa (sample "
        "variance, squared pixels) is compared with the ground truth's (GT). Definitions: "
        "docs/metrics.md.\n";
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
  csv << kLeaderboardCsvHeader << "\n";
  for (const SplitScore& s : r.splits) {
    for (const MethodScore& m : s.methods) {
      const auto& x = m.metrics;
      csv << s.name << "," << m.name << "," << Exact(x.fvmd) << "," << Exact(x.fvmd_s) << ","
          << Exact(x.best_of_k) << "," << Exact(x.mse_min) << "," << Exact(x.mse_mean) << ","
          << Exact(x.mse_meant) << "," << Exact(Lrtl(x)) << "," << Exact(x.kappa) << ","
          << Exact(x.kappa_gt) << "\n";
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
                         {"timings",
                          {{"predict_seconds", m.predict_seconds},
                           {"score_seconds", m.score_seconds},
                           {"cached_scenes", m.cached_scenes}}},
                         {"scenes", scenes}});
    }
    sj["methods"] = methods;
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
