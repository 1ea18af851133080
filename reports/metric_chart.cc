#include "reports/metric_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "reports/leaderboard.h"

namespace ft::reports {
namespace {

using benchmarks::MethodScore;
using metrics::MetricColumn;

constexpr int kBar = 18, kGap = 6, kLabelW = 170, kPlotW = 220, kValueW = 80, kTop = 28;
// a log axis spans at most this many decades below its largest value
constexpr double kMaxDecades = 6.0;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Maps values to x offsets in [0, kPlotW], linearly from 0 or logarithmically between
// decades.
struct Axis {
  bool log = false;
  double lo = 0.0, hi = 0.0;  // linear: [0, hi]; log: [log10 lo, log10 hi]

  double X(double v) const {
    if (!std::isfinite(v)) return 0.0;
    if (!log) return hi > 0 ? std::clamp(v / hi, 0.0, 1.0) * kPlotW : 0.0;
    if (v <= 0) return 0.0;
    return std::clamp((std::log10(v) - lo) / (hi - lo), 0.0, 1.0) * kPlotW;
  }
};

Axis MakeAxis(const std::vector<double>& values) {
  double min_pos = std::numeric_limits<double>::infinity(), max = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    max = std::max(max, std::fabs(v));
    if (v > 0) min_pos = std::min(min_pos, v);
  }
  Axis a;
  a.log = UseLogAxis(min_pos, max);
  if (!a.log) {
    a.hi = max;
    return a;
  }
  a.hi = std::ceil(std::log10(max));
  a.lo = std::max(std::floor(std::log10(min_pos)), a.hi - kMaxDecades);
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  return a;
}

}  // namespace

bool UseLogAxis(double lo, double hi) {
  return std::isfinite(lo) && std::isfinite(hi) && lo > 0 && hi / lo > 100.0;
}

std::string MetricChart(const benchmarks::SplitScore& s, const MetricColumn& c,
                        const std::vector<std::size_t>& order) {
  const std::size_t column = metrics::ColumnIndex(c);
  const MetricColumn* ref = c.reference ? metrics::FindMetricColumn(c.reference) : nullptr;
  const double reference = ref && !s.methods.empty() ? ref->get(s.methods.front().metrics) : NAN;

  // the axis covers every value, interval bound and the reference
  std::vector<double> all = {reference};
  for (const MethodScore& m : s.methods) {
    all.push_back(c.get(m.metrics));
    all.push_back(m.statistics.IntervalOf(column).lo);
    all.push_back(m.statistics.IntervalOf(column).hi);
  }
  const Axis axis = MakeAxis(all);

  std::ostringstream h;
  const int height = kTop + 14 + static_cast<int>(order.size()) * (kBar + kGap);
  const int width = kLabelW + kPlotW + kValueW;
  h << "<svg class=\"chart\" data-metric=\"" << c.key << "\" data-scale=\""
    << (axis.log ? "log" : "linear") << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
    << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height
    << "\" role=\"img\" aria-label=\"" << c.key << "\">\n<text x=\"0\" y=\"16\" class=\"ctitle\">"
    << c.title << (axis.log ? " (log scale)" : "") << "</text>\n";
  int y = kTop;
  for (std::size_t i : order) {
    const MethodScore& m = s.methods[i];
    const double v = c.get(m.metrics);
    const double len = axis.X(v);
    const char* fill = m.floor ? "#2a9d8f" : m.privileged ? "#8d99ae" : "#5b5bd6";
    h << "<text x=\"" << kLabelW - 6 << "\" y=\"" << y + 13 << "\" text-anchor=\"end\">"
      << HtmlEscape(m.name) << "</text><rect x=\"" << kLabelW << "\" y=\"" << y << "\" width=\""
      << Num(std::max(len, 1.0)) << "\" height=\"" << kBar << "\" fill=\"" << fill << "\"/>";
    double right = len;
    const metrics::Interval ci = m.statistics.IntervalOf(column);
    if (std::isfinite(ci.lo)) {
      // the 95 % interval as a whisker across the bar's end
      const double x0 = kLabelW + axis.X(ci.lo);
      const double x1 = kLabelW + axis.X(ci.hi);
      const int ym = y + kBar / 2;
      h << "<path class=\"whisker\" d=\"M" << Num(x0) << " " << ym << "H" << Num(x1) << "M"
        << Num(x0) << " " << ym - 4 << "V" << ym + 4 << "M" << Num(x1) << " " << ym - 4 << "V"
        << ym + 4 << "\" stroke=\"#222\" fill=\"none\"/>";
      right = std::max(right, x1 - kLabelW);
    }
    h << "<text x=\"" << Num(kLabelW + right + 4) << "\" y=\"" << y + 13 << "\">" << FormatMetric(v)
      << "</text>\n";
    y += kBar + kGap;
  }
  if (std::isfinite(reference)) {
    const double x = kLabelW + axis.X(reference);
    h << "<line class=\"reference\" x1=\"" << Num(x) << "\" y1=\"24\" x2=\"" << Num(x) << "\" y2=\""
      << y << "\" stroke=\"#e76f51\" stroke-dasharray=\"4 3\"/><text x=\"" << Num(x + 3)
      << "\" y=\"24\" fill=\"#e76f51\">ground truth " << FormatMetric(reference) << "</text>\n";
  }
  // the axis' ends
  const auto end_label = [&](double e) {
    return axis.log ? FormatMetric(std::pow(10.0, e)) : FormatMetric(e);
  };
  h << "<text class=\"axis\" x=\"" << kLabelW << "\" y=\"" << y + 10 << "\">"
    << (axis.log ? end_label(axis.lo) : "0") << "</text><text class=\"axis\" x=\""
    << kLabelW + kPlotW << "\" y=\"" << y + 10 << "\" text-anchor=\"end\">" << end_label(axis.hi)
    << "</text>\n</svg>\n";
  return h.str();
}

}  // namespace ft::reports
