// Inference API: shapes, determinism, checkpoint round trip, bad checkpoints.
#include "model/forecaster.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "model/network.h"
#include "tests/model/tiny_model.h"

namespace ft::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ForecasterTest : public ::testing::TestWithParam<Variant> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ft_forecaster_test_" + std::to_string(::getpid()) + "_" +
            std::to_string(static_cast<int>(GetParam())));
    fs::remove_all(dir_);
    torch::manual_seed(3);
    ForecasterNet net(testing::TinyConfig(GetParam()), fs::path());
    // give the zero-initialised output layers some weight so samples depend on everything
    torch::NoGradGuard no_grad;
    for (auto& p : net->parameters()) p.add_(torch::randn_like(p) * 0.05);
    SaveCheckpoint(dir_ / "ckpt", net, {{"note", "random weights"}});
    frame_ = Image8{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3)};
    for (std::size_t i = 0; i < frame_.pixels.size(); ++i) frame_.pixels[i] = (i * 37) % 251;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  Image8 frame_;
};

TEST_P(ForecasterTest, SampleShapeAndRange) {
  const Forecaster f = Forecaster::Load(dir_ / "ckpt");
  EXPECT_EQ(f.variant(), GetParam());
  EXPECT_EQ(f.frames(), 4);
  EXPECT_EQ(f.grid(), 8);
  EXPECT_GT(f.NumParameters(), 1000);
  const std::vector<float> s = f.Sample(frame_, 5, 11);
  ASSERT_EQ(s.size(), 5u * 4 * 8 * 8 * 2);
  for (float v : s) ASSERT_TRUE(std::isfinite(v));
}

TEST_P(ForecasterTest, FixedSeedIsDeterministic) {
  const Forecaster f = Forecaster::Load(dir_ / "ckpt");
  const auto a = f.Sample(frame_, 3, 7);
  const auto b = f.Sample(frame_, 3, 7);
  EXPECT_EQ(a, b);
  const auto c = f.Sample(frame_, 3, 8);
  const std::size_t per = a.size() / 3;
  if (GetParam() == Variant::kRegression) {
    EXPECT_EQ(a, c);  // deterministic variant: seed-independent, K equal copies
    EXPECT_TRUE(std::equal(a.begin(), a.begin() + per, a.begin() + per));
  } else {
    EXPECT_NE(a, c);
    EXPECT_FALSE(std::equal(a.begin(), a.begin() + per, a.begin() + per));  // samples differ
  }
}

TEST_P(ForecasterTest, SaveLoadRoundTripGivesIdenticalSamples) {
  const Forecaster a = Forecaster::Load(dir_ / "ckpt");
  a.Save(dir_ / "copy");
  const Forecaster b = Forecaster::Load(dir_ / "copy");
  EXPECT_EQ(a.Sample(frame_, 4, 99), b.Sample(frame_, 4, 99));
  EXPECT_THAT(b.TrainingRecord(), HasSubstr("random weights"));
}

TEST_P(ForecasterTest, WrongFrameSizeIsAnInputError) {
  const Forecaster f = Forecaster::Load(dir_ / "ckpt");
  Image8 small{16, 16, 3, std::vector<std::uint8_t>(16 * 16 * 3)};
  EXPECT_THAT([&] { f.Sample(small, 2, 0); },
              ThrowsMessage<InputError>(HasSubstr("expects RGB 32x32")));
  EXPECT_THAT([&] { f.Sample(frame_, 0, 0); }, ThrowsMessage<InputError>(HasSubstr("k must")));
}

TEST_P(ForecasterTest, OtherGridOrFramesIsAClearError) {
  const Forecaster f = Forecaster::Load(dir_ / "ckpt");
  EXPECT_NO_THROW(f.CheckCompatible(4, 8, 8, 32));
  EXPECT_THAT([&] { f.CheckCompatible(24, 32, 32, 256); },
              ThrowsMessage<InputError>(HasSubstr("was trained for T=4, grid 8x8")));
}

TEST_P(ForecasterTest, CorruptedWeightsAreDetected) {
  {
    std::fstream w(dir_ / "ckpt" / "weights.pt", std::ios::in | std::ios::out | std::ios::binary);
    w.seekp(200);
    w.put('\x5a');
  }
  EXPECT_THAT([&] { Forecaster::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("corrupted")));
}

TEST_P(ForecasterTest, ConfigOfAnotherGridDoesNotFitTheWeights) {
  // a config.json edited to another grid (checksum still matching) must not load silently
  Json j = Json::parse(ReadFile(dir_ / "ckpt" / "config.json"));
  j["model"]["grid"] = 16;
  WriteJsonFile(dir_ / "ckpt" / "config.json", j);
  EXPECT_THAT([&] { Forecaster::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("another shape")));
}

TEST_P(ForecasterTest, TruncatedWeightsAreAnInputError) {
  // a truncated file whose checksum was updated: the archive itself is unreadable
  const std::string bytes = ReadFile(dir_ / "ckpt" / "weights.pt");
  WriteFileAtomic(dir_ / "ckpt" / "weights.pt", bytes.substr(0, bytes.size() / 2));
  Json j = Json::parse(ReadFile(dir_ / "ckpt" / "config.json"));
  j["weights"]["sha256"] = Sha256File(dir_ / "ckpt" / "weights.pt");
  WriteJsonFile(dir_ / "ckpt" / "config.json", j);
  EXPECT_THAT([&] { Forecaster::Load(dir_ / "ckpt"); },
              ThrowsMessage<InputError>(HasSubstr("not a readable weights file")));
}

INSTANTIATE_TEST_SUITE_P(Variants, ForecasterTest,
                         ::testing::Values(Variant::kForecaster, Variant::kRawFlow,
                                           Variant::kRegression),
                         [](const auto& info) {
                           std::string n = VariantName(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

TEST(ForecasterLoadTest, MissingOrGarbageCheckpointIsAnInputError) {
  const fs::path dir = fs::temp_directory_path() / ("ft_forecaster_bad_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  EXPECT_THAT([&] { Forecaster::Load(dir); }, ThrowsMessage<InputError>(HasSubstr("no config.json")));
  fs::create_directories(dir);
  WriteFileAtomic(dir / "config.json", std::string("{not json"));
  EXPECT_THAT([&] { Forecaster::Load(dir); }, ThrowsMessage<InputError>(HasSubstr("config.json")));
  WriteFileAtomic(dir / "config.json", std::string("{\"format\": \"something-else\"}"));
  EXPECT_THAT([&] { Forecaster::Load(dir); },
              ThrowsMessage<InputError>(HasSubstr("futuretracks-forecaster")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ft::model
