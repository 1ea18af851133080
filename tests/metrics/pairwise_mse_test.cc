#include "metrics/pairwise_mse.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/metrics/test_tracks.h"

namespace ft::metrics {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(MseTest, ShiftGivesSquaredShiftOverFutureFramesOnly) {
  testing::Tracks a(1, 6, 3, 5);
  for (std::size_t e = 0; e < a.Data().size(); ++e) a.Data()[e] = static_cast<float>(e % 97);
  auto b = a;  // integer positions: the shifted copy is exact
  for (int t = 0; t < 6; ++t) {
    for (int gy = 0; gy < 3; ++gy) {
      for (int gx = 0; gx < 5; ++gx) {
        // frame 0 differs wildly but is not scored; later frames shift by (3, -4): |d|^2 = 25
        b.At(0, t, gy, gx, 0) += t == 0 ? 100.0f : 3.0f;
        b.At(0, t, gy, gx, 1) -= t == 0 ? 100.0f : 4.0f;
      }
    }
  }
  EXPECT_EQ(Mse(a.View().Sample(0), b.View().Sample(0), 6, 15), 25.0);
  EXPECT_EQ(Mse(a.View().Sample(0), a.View().Sample(0), 6, 15), 0.0);
}

TEST(PairwiseMseTest, EntriesEqualSingleMse) {
  const auto pred = testing::RandomWalkTracks(7, 9, 6, 5, 2);
  const auto gt = testing::RandomWalkTracks(3, 9, 6, 5, 3);
  const PairwiseMse m = ComputePairwiseMse(pred.View(), gt.View());
  ASSERT_EQ(m.num_pred, 7);
  ASSERT_EQ(m.num_gt, 3);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(m.At(i, j), Mse(pred.View().Sample(i), gt.View().Sample(j), 9, 30));
      EXPECT_GT(m.At(i, j), 0.0);
    }
  }
}

TEST(PairwiseMseTest, IndependentOfThreadCount) {
  // long samples: several cache chunks per entry
  const auto pred = testing::RandomWalkTracks(9, 20, 16, 16, 4);
  const auto gt = testing::RandomWalkTracks(6, 20, 16, 16, 5);
  const PairwiseMse one = ComputePairwiseMse(pred.View(), gt.View(), 1);
  for (int threads : {2, 3, 7}) {
    EXPECT_EQ(ComputePairwiseMse(pred.View(), gt.View(), threads).values, one.values);
  }
}

TEST(PairwiseMseTest, TheSelfMatrixIsTheFullOnesBitsForAnyThreadCount) {
  // 9 samples: blocks of 4 rows with a partial last one; several cache chunks per entry
  const auto set = testing::RandomWalkTracks(9, 20, 16, 16, 8);
  const PairwiseMse full = ComputePairwiseMse(set.View(), set.View(), 1);
  for (int threads : {1, 2, 3}) {
    const PairwiseMse self = ComputeSelfPairwiseMse(set.View(), threads);
    EXPECT_EQ(self.num_pred, 9);
    EXPECT_EQ(self.num_gt, 9);
    EXPECT_EQ(self.values, full.values) << threads << " threads";
  }
  const auto one = testing::RandomWalkTracks(1, 4, 4, 4, 9);
  EXPECT_EQ(ComputeSelfPairwiseMse(one.View()).values, std::vector<double>{0.0});
}

TEST(PairwiseMseTest, RejectsMismatchedGrids) {
  const auto a = testing::RandomWalkTracks(2, 9, 6, 5, 6);
  const auto b = testing::RandomWalkTracks(2, 9, 5, 6, 7);
  EXPECT_THAT([&] { ComputePairwiseMse(a.View(), b.View()); },
              ThrowsMessage<ft::InputError>(HasSubstr("differ in [T, Gy, Gx]")));
  const auto one_frame = testing::RandomWalkTracks(2, 1, 6, 5, 8);
  EXPECT_THAT([&] { ComputePairwiseMse(one_frame.View(), one_frame.View()); },
              ThrowsMessage<ft::InputError>(HasSubstr("needs at least 2")));
}

}  // namespace
}  // namespace ft::metrics
