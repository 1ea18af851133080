// The energy distance: its definition computed directly, zero for one shared point mass,
// 2c for a point mass moved by c px, order invariance, and the unbiased form's value for a set
// scored against itself.
#include "metrics/energy_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using testing::RandomWalkTracks;
using testing::Tracks;

// d(a, b) of two samples, straight from the definition (future frames, all points).
double Distance(const TrackSetView& a, std::int64_t i, const TrackSetView& b, std::int64_t j) {
  double sum = 0.0;
  const std::int64_t n = a.NumPoints();
  for (std::int64_t t = 1; t < a.num_frames; ++t) {
    for (std::int64_t p = 0; p < 2 * n; ++p) {
      const double d = static_cast<double>(a.Frame(i, t)[p]) - b.Frame(j, t)[p];
      sum += d * d;
    }
  }
  return std::sqrt(sum / static_cast<double>((a.num_frames - 1) * n));
}

double Direct(const TrackSetView& x, const TrackSetView& y) {
  const std::int64_t k = x.num_samples, f = y.num_samples;
  double cross = 0.0, xx = 0.0, yy = 0.0;
  for (std::int64_t i = 0; i < k; ++i)
    for (std::int64_t j = 0; j < f; ++j) cross += Distance(x, i, y, j);
  for (std::int64_t i = 0; i < k; ++i)
    for (std::int64_t j = 0; j < k; ++j) xx += i != j ? Distance(x, i, x, j) : 0.0;
  for (std::int64_t i = 0; i < f; ++i)
    for (std::int64_t j = 0; j < f; ++j) yy += i != j ? Distance(y, i, y, j) : 0.0;
  return 2.0 * cross / (k * f) - xx / (k * (k - 1.0)) - yy / (f * (f - 1.0));
}

// K copies of sample 0 of `tracks`, each moved by (dx, dy) at every future frame.
Tracks Copies(const Tracks& tracks, std::int64_t k, float dx, float dy) {
  Tracks out(k, tracks.T(), tracks.Gy(), tracks.Gx());
  const std::int64_t per = tracks.T() * tracks.Gy() * tracks.Gx() * 2;
  for (std::int64_t s = 0; s < k; ++s) {
    for (std::int64_t e = 0; e < per; ++e) {
      const bool future = e >= tracks.Gy() * tracks.Gx() * 2;
      out.Data()[s * per + e] = tracks.View().data[e] + (future ? (e % 2 ? dy : dx) : 0.0f);
    }
  }
  return out;
}

TEST(EnergyDistance, MatchesTheDefinition) {
  const Tracks x = RandomWalkTracks(5, 18, 4, 6, 1), y = RandomWalkTracks(7, 18, 4, 6, 2);
  const double ed = EnergyDistance(x.View(), y.View());
  EXPECT_NEAR(ed, Direct(x.View(), y.View()), 1e-9 * std::fabs(ed));
}

TEST(EnergyDistance, IsZeroForOneSharedPointMassAndTwiceTheShiftForAMovedOne) {
  const Tracks base = RandomWalkTracks(1, 16, 4, 4, 3);
  EXPECT_EQ(EnergyDistance(Copies(base, 4, 0, 0).View(), Copies(base, 6, 0, 0).View()), 0.0);
  // every point moved by (3, 4): d = 5 px between the sets (up to float32 rounding of the
  // moved positions), 0 within each
  EXPECT_NEAR(EnergyDistance(Copies(base, 4, 3, 4).View(), Copies(base, 6, 0, 0).View()), 10.0,
              1e-5);
}

TEST(EnergyDistance, ASetAgainstItselfGivesTheUnbiasedFormsSmallNegativeValue) {
  // ED(X, X) = 2 S / K^2 - 2 S / (K (K - 1)), S the sum of d over ordered pairs i != j
  const Tracks x = RandomWalkTracks(6, 16, 4, 4, 4);
  double pairs = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) pairs += i != j ? Distance(x.View(), i, x.View(), j) : 0.0;
  const double want = 2.0 * pairs / 36.0 - 2.0 * pairs / 30.0;
  EXPECT_NEAR(EnergyDistance(x.View(), x.View()), want, 1e-9 * std::fabs(want));
  EXPECT_LT(EnergyDistance(x.View(), x.View()), 0.0);
}

TEST(EnergyDistance, DoesNotDependOnTheOrderOfTheSamples) {
  const Tracks x = RandomWalkTracks(5, 17, 4, 5, 5), y = RandomWalkTracks(4, 17, 4, 5, 6);
  Tracks reversed(5, 17, 4, 5);
  const std::int64_t per = x.View().SampleStride();
  for (std::int64_t s = 0; s < 5; ++s) {
    for (std::int64_t e = 0; e < per; ++e)
      reversed.Data()[s * per + e] = x.View().data[(4 - s) * per + e];
  }
  const double ed = EnergyDistance(x.View(), y.View());
  EXPECT_NEAR(EnergyDistance(reversed.View(), y.View()), ed, 1e-12 * std::fabs(ed));
}

TEST(EnergyDistance, IsUndefinedWithoutPairsAndSameForAnyThreadCount) {
  const Tracks one = RandomWalkTracks(1, 16, 4, 4, 7), y = RandomWalkTracks(4, 16, 4, 4, 8);
  EXPECT_TRUE(std::isnan(EnergyDistance(one.View(), y.View())));
  const Tracks x = RandomWalkTracks(9, 16, 4, 4, 9);
  EXPECT_EQ(EnergyDistance(x.View(), y.View(), 1), EnergyDistance(x.View(), y.View(), 4));
}

}  // namespace
}  // namespace ft::metrics
