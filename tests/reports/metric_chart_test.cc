// A metric's bar chart: a linear axis for values within two decades and a logarithmic one
// (said in its title) beyond, a bar per method in the order given, whiskers for intervals.
#include "reports/metric_chart.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ft::reports {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
  return n;
}

benchmarks::SplitScore Split(double a, double b) {
  benchmarks::SplitScore s;
  benchmarks::MethodScore m;
  m.name = "first";
  m.metrics.lrtl = a;
  s.methods.push_back(m);
  m.name = "second";
  m.metrics.lrtl = b;
  m.statistics.intervals.assign(metrics::MetricColumns().size(), std::nullopt);
  m.statistics.intervals[static_cast<std::size_t>(metrics::FindMetricColumn("lrtl") -
                                                  metrics::MetricColumns().data())] =
      metrics::Interval{b * 0.9, b * 1.1};
  s.methods.push_back(m);
  return s;
}

TEST(MetricChart, UsesALogAxisBeyondTwoDecades) {
  EXPECT_FALSE(UseLogAxis(2.0, 150.0));
  EXPECT_TRUE(UseLogAxis(2.0, 1621.0));
  EXPECT_FALSE(UseLogAxis(0.0, 1621.0));  // no positive lower end
  const metrics::MetricColumn& lrtl = *metrics::FindMetricColumn("lrtl");
  const std::string log = MetricChart(Split(2.0, 1621.0), lrtl, {0, 1});
  EXPECT_THAT(log, HasSubstr("data-scale=\"log\""));
  EXPECT_THAT(log, HasSubstr("LRTL ↓ (log scale)"));
  const std::string linear = MetricChart(Split(2.0, 15.0), lrtl, {0, 1});
  EXPECT_THAT(linear, HasSubstr("data-scale=\"linear\""));
  EXPECT_THAT(linear, Not(HasSubstr("log scale")));
}

TEST(MetricChart, DrawsTheMethodsInTheOrderGivenWithWhiskers) {
  const std::string svg = MetricChart(Split(2.0, 15.0), *metrics::FindMetricColumn("lrtl"), {1, 0});
  EXPECT_LT(svg.find(">second</text>"), svg.find(">first</text>"));
  EXPECT_EQ(Count(svg, "<rect "), 2u);
  EXPECT_EQ(Count(svg, "class=\"whisker\""), 1u);  // only "second" has an interval
}

}  // namespace
}  // namespace ft::reports
