// The out-of-frame convention: the window of a frame with its margin, the clamp, and its
// effect on the suite: a point thrown to 1e5 px moves every metric by a bounded amount with it
// and by orders of magnitude more without.
#include "metrics/clip_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "metrics/metric_columns.h"
#include "metrics/metric_suite.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using testing::RandomWalkTracks;
using testing::Tracks;

TEST(ClipWindow, IsTheFrameExtendedByTheMarginOnEverySide) {
  const ClipWindow w = ClipWindow::Frame(256, 192);
  EXPECT_EQ(w.x_lo, -256.0f);
  EXPECT_EQ(w.x_hi, 512.0f);
  EXPECT_EQ(w.y_lo, -192.0f);
  EXPECT_EQ(w.y_hi, 384.0f);
  const ClipWindow none = ClipWindow::Frame(100, 50, 0.0);
  EXPECT_EQ(none.x_lo, 0.0f);
  EXPECT_EQ(none.y_hi, 50.0f);
  EXPECT_THROW(ClipWindow::Frame(0, 10), ft::InputError);
  EXPECT_THROW(ClipWindow::Frame(10, 10, -1.0), ft::InputError);
}

TEST(ClipWindow, ClampsEachCoordinateOnItsOwnAxis) {
  Tracks t(1, 2, 1, 2);
  t.Data() = {-1e5f, 10.0f, 20.0f, 3e5f, 600.0f, -400.0f, 100.0f, 200.0f};
  const std::vector<float> c = ClampedCopy(t.View(), ClipWindow::Frame(256, 256));
  EXPECT_EQ(c,
            (std::vector<float>{-256.0f, 10.0f, 20.0f, 512.0f, 512.0f, -256.0f, 100.0f, 200.0f}));
}

TEST(ClipWindow, BoundsWhatOneFarPointDoesToEveryMetric) {
  const Tracks gt = RandomWalkTracks(6, 17, 8, 8, 11), pred = RandomWalkTracks(6, 17, 8, 8, 12);
  const auto thrown = [&](float x) {
    Tracks t = pred;
    t.At(2, 16, 3, 3, 0) = x;  // one coordinate of one sample flung off screen
    return t;
  };
  std::vector<std::int32_t> objects(64, 1);
  const auto suite = [&](const Tracks& p, bool clip) {
    MetricSuiteOptions o;
    o.threads = 1;
    if (clip) o.clip = ClipWindow::Frame(256, 256);
    return ComputeMetricSuite({{p.View(), gt.View(), objects.data()}}, o);
  };
  const MetricSuiteResult base = suite(pred, true), far = suite(thrown(1e5f), true),
                          farther = suite(thrown(1e7f), true), raw = suite(thrown(1e5f), false);
  // with the convention, how far beyond the window the point went does not matter
  for (const MetricColumn& c : MetricColumns()) {
    EXPECT_EQ(c.get(far), c.get(farther)) << c.key;
    if (std::string(c.key) == "kappa_gt") EXPECT_EQ(c.get(base), c.get(far));  // truth untouched
  }
  // the clamped coordinate is under 768 px from the walk's: kappa moves by less than
  // 768^2 over the K T Gy Gx terms of its mean, and MSE mean by less than 768^2 / ((T - 1) Gy Gx)
  EXPECT_LT(std::fabs(far.kappa - base.kappa), 768.0 * 768.0 / (6 * 17 * 64));
  EXPECT_LT(std::fabs(far.mse_mean - base.mse_mean), 768.0 * 768.0 / (16 * 64));
  // without it, one point dominates the squared-pixel metrics
  EXPECT_GT(raw.kappa - base.kappa, 1000 * std::fabs(far.kappa - base.kappa));
  EXPECT_GT(raw.mse_mean - base.mse_mean, 1000 * std::fabs(far.mse_mean - base.mse_mean));
}

}  // namespace
}  // namespace ft::metrics
