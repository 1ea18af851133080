// Nearest-neighbour retrieval: the training scenes nearest by frame-0 thumbnail lend their
// displacements; another grid than the index's is refused.
#include "benchmarks/methods/nearest_neighbour.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/benchmarks/methods/method_inputs.h"

namespace ft::benchmarks {
namespace {

using ::testing::ElementsAre;
using testing::Flat;
using ::testing::HasSubstr;
using testing::SmallInput;
using ::testing::ThrowsMessage;

TEST(NearestNeighbour, RetrievesBySimilarityAndTransfersDisplacements) {
  // two training scenes: a dark one moving right by t px, a bright one moving down by 2t px
  auto index = std::make_shared<TrainIndex>();
  index->split = "train";
  index->frames = 3;
  index->grid_y = index->grid_x = 4;
  index->ids = {"00000", "00001"};
  index->thumbs = {Thumbnail(Flat(10)), Thumbnail(Flat(240))};
  for (int s = 0; s < 2; ++s) {
    std::vector<float> d(3 * 16 * 2, 0.0f);
    for (int t = 0; t < 3; ++t) {
      for (int i = 0; i < 16; ++i) d[(t * 16 + i) * 2 + s] = static_cast<float>((s + 1) * t);
    }
    index->displacements.push_back(d);
  }
  EXPECT_THAT(index->Nearest(Thumbnail(Flat(230)), 3), ElementsAre(1, 0, 1));

  const Image8 bright = Flat(230);
  const ForecastInput in = SmallInput(bright);
  NearestNeighbourMethod f(index);
  const std::vector<float> out = f.Predict(in);
  // sample 0 is the bright scene's motion: y + 2t, x unchanged
  const std::size_t frame = in.query.size();
  EXPECT_EQ(out[2 * frame + 0], in.query[0]);
  EXPECT_EQ(out[2 * frame + 1], in.query[1] + 4.0f);
  // sample 1 the dark one's: x + t
  EXPECT_EQ(out[3 * frame + 2 * frame + 0], in.query[0] + 2.0f);
}

TEST(NearestNeighbour, RejectsAnotherGrid) {
  auto index = std::make_shared<TrainIndex>();
  index->split = "train";
  index->frames = 3;
  index->grid_y = index->grid_x = 8;
  index->ids = {"00000"};
  index->thumbs = {Thumbnail(Flat(10))};
  index->displacements = {std::vector<float>(3 * 64 * 2, 0.0f)};
  const Image8 im = Flat(10);
  NearestNeighbourMethod f(index);
  EXPECT_THAT([&] { f.Predict(SmallInput(im)); },
              ThrowsMessage<InputError>(HasSubstr("8 x 8 grid")));
}

}  // namespace
}  // namespace ft::benchmarks
