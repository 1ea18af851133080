#include "metrics/metric_columns.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace ft::metrics {
namespace {

double Fvmd(const MetricSuiteResult& m) { return m.fvmd; }
double FvmdS(const MetricSuiteResult& m) { return m.fvmd_s; }
double BestOfK(const MetricSuiteResult& m) { return m.best_of_k; }
double MseMin(const MetricSuiteResult& m) { return m.mse_min; }
double MseMean(const MetricSuiteResult& m) { return m.mse_mean; }
double MseMeanT(const MetricSuiteResult& m) { return m.mse_meant; }
double Lrtl(const MetricSuiteResult& m) {
  return m.lrtl.has_value() ? *m.lrtl : std::numeric_limits<double>::quiet_NaN();
}
std::int64_t LrtlCount(const MetricSuiteResult& m) { return m.lrtl_count; }
bool LrtlComputed(const MetricSuiteResult& m) { return m.lrtl.has_value(); }
double Kappa(const MetricSuiteResult& m) { return m.kappa; }
double KappaGt(const MetricSuiteResult& m) { return m.kappa_gt; }
double EnergyDistance(const MetricSuiteResult& m) { return m.energy_distance; }

MetricColumn Column(const char* key, const char* title, const char* unit, Better better,
                    double (*get)(const MetricSuiteResult&), int table_position) {
  MetricColumn c{key, title, unit, better, get};
  c.table_position = table_position;
  return c;
}

std::vector<MetricColumn> MakeColumns() {
  std::vector<MetricColumn> c;
  c.push_back(Column("fvmd", "FVMD ↓", "", Better::kLower, Fvmd, 0));
  c.back().per_scene = false;  // one distance over the pooled clips of all scenes
  c.push_back(Column("fvmd_s", "FVMD(S) ↓", "", Better::kLower, FvmdS, 1));
  c.push_back(Column("best_of_k", "Best-of-K ↓", "px²", Better::kLower, BestOfK, 2));
  c.push_back(Column("mse_min", "MSE min ↓", "px²", Better::kLower, MseMin, 5));
  c.push_back(Column("mse_mean", "MSE mean ↓", "px²", Better::kLower, MseMean, 6));
  c.push_back(Column("mse_meant", "MSE meanT ↓", "px²", Better::kLower, MseMeanT, 7));
  c.push_back(Column("lrtl", "LRTL ↓", "px", Better::kLower, Lrtl, 4));
  c.back().count = LrtlCount;
  c.back().computed = LrtlComputed;
  c.push_back(Column("kappa", "kappa", "px²", Better::kMatchReference, Kappa, 8));
  c.back().reference = "kappa_gt";
  c.push_back(Column("kappa_gt", "kappa (GT)", "px²", Better::kNone, KappaGt, -1));
  c.push_back(Column("energy_distance", "Energy dist. ↓", "px", Better::kLower, EnergyDistance, 3));
  return c;
}

}  // namespace

const std::vector<MetricColumn>& MetricColumns() {
  static const std::vector<MetricColumn> columns = MakeColumns();
  return columns;
}

std::vector<const MetricColumn*> TableColumns() {
  std::vector<const MetricColumn*> out;
  for (const MetricColumn& c : MetricColumns()) {
    if (c.table_position >= 0) out.push_back(&c);
  }
  std::sort(out.begin(), out.end(), [](const MetricColumn* a, const MetricColumn* b) {
    return a->table_position < b->table_position;
  });
  return out;
}

const MetricColumn* FindMetricColumn(const char* key) {
  for (const MetricColumn& c : MetricColumns()) {
    if (std::strcmp(c.key, key) == 0) return &c;
  }
  return nullptr;
}

std::size_t ColumnIndex(const MetricColumn& column) {
  return static_cast<std::size_t>(&column - MetricColumns().data());
}

const MetricColumn& HeadlineColumn() { return *FindMetricColumn("fvmd_s"); }

double RankingFigure(const MetricColumn& column, const MetricSuiteResult& m) {
  switch (column.better) {
    case Better::kLower:
      return column.get(m);
    case Better::kMatchReference: {
      const MetricColumn* ref = FindMetricColumn(column.reference);
      return ref ? std::fabs(column.get(m) - ref->get(m))
                 : std::numeric_limits<double>::quiet_NaN();
    }
    case Better::kNone:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace ft::metrics
