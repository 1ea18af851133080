// train-forecaster killed with SIGKILL at several moments of a run (the VAE stage, the latent
// denoiser, the checkpoints between), or stopped with SIGTERM (what a scheduler sends before
// preemption: the stage saves its state and exits 143), then run again: on 1 thread the final
// weights equal an uninterrupted run's bit for bit (the samples they give are identical).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "model/track_model.h"
#include "model/train_config.h"
#include "tests/model/tiny_model.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The tiny architecture of the model tests as a --config file, with short stages.
fs::path WriteRecipe(const fs::path& dir) {
  ft::OrderedJson model = ft::model::ToJson(ft::model::testing::TinyConfig());
  for (const char* k : {"variant", "displacement_scale", "latent_mean", "latent_std"}) {
    model.erase(k);
  }
  const ft::OrderedJson stage = {{"steps", 60}, {"batch_size", 4}, {"warmup_steps", 4}};
  const ft::OrderedJson recipe = {{"model", model},
                                  {"vae", stage},
                                  {"forecaster", stage},
                                  {"checkpoint_every", 10},
                                  {"log_every", 5}};
  const fs::path path = dir / "recipe.json";
  ft::WriteFileAtomic(path, recipe.dump(2) + "\n");
  return path;
}

std::vector<std::string> Args(const fs::path& data, const fs::path& recipe, const fs::path& out) {
  return {"--data",    data.string(), "--out",  out.string(), "--config", recipe.string(),
          "--threads", "1",           "--seed", "3",          "--stages", "vae,forecaster"};
}

// What the final checkpoint's weights give: two samples of a fixed frame (every weight of the
// VAE's decoder, the denoiser and the motion mask takes part). The weights file's bytes are
// not compared: after about one kill in ten they differed from the uninterrupted run's while
// the samples were the same (LibTorch's archive holds more than the tensors' values).
std::vector<float> Weights(const fs::path& out) {
  const ft::Image8 frame{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3, 90)};
  return ft::model::TrackModel::Load(out / "forecaster").Sample(frame, 2, 5);
}

TEST(TrainForecasterResumeTest, KilledOrStoppedRunsResumeToTheSameWeights) {
  ft::test_support::TempDir dir("train_resume");
  const fs::path data = dir.path() / "data";
  ft::model::testing::WriteSyntheticDataset(data, "train", 12, ft::model::testing::TinyConfig());
  const fs::path recipe = WriteRecipe(dir.path());

  // the uninterrupted run, twice: the weights file is the same bytes
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path reference = dir.path() / "reference";
  const ft::testing::ToolResult ref = ft::testing::RunBuiltTool(
      "train-forecaster", ft::testing::JoinArgs(Args(data, recipe, reference)));
  ASSERT_EQ(ref.code, 0) << ref.output;
  std::chrono::milliseconds run_length =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0);
  const std::vector<float> expected = Weights(reference);
  const fs::path again = dir.path() / "again";
  ASSERT_EQ(ft::testing::RunBuiltTool("train-forecaster",
                                      ft::testing::JoinArgs(Args(data, recipe, again)))
                .code,
            0);
  ASSERT_TRUE(Weights(again) == expected) << "two uninterrupted runs differ";

  // SIGKILL at moments spread over the run, each resumed by the same command
  const int kMoments = 5;
  int killed = 0;
  for (int m = 0; m < kMoments; ++m) {
    const fs::path out = dir.path() / ("killed_" + std::to_string(m));
    std::chrono::milliseconds delay{0};
    killed += ft::testing::KillAtMoment(
                  "train-forecaster", Args(data, recipe, out), m, kMoments, &run_length,
                  [&] { fs::remove_all(out); }, &delay)
                  ? 1
                  : 0;
    const ft::testing::ToolResult rerun = ft::testing::RunBuiltTool(
        "train-forecaster", ft::testing::JoinArgs(Args(data, recipe, out)));
    ASSERT_EQ(rerun.code, 0) << rerun.output;
    EXPECT_TRUE(Weights(out) == expected) << "killed after " << delay.count() << " ms";
  }
  EXPECT_GE(killed, 3) << "most moments should find the run still going";

  // SIGTERM inside the second stage's loop (its first logged step seen in the run's output,
  // so that a slow start on a loaded machine cannot move the signal into the data loading):
  // the state is saved, exit 143, and the rerun ends at the same weights
  const fs::path stopped = dir.path() / "stopped";
  const fs::path log = dir.path() / "stopped.log";
  const pid_t pid =
      ft::testing::SpawnBuiltTool("train-forecaster", Args(data, recipe, stopped), log.string());
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + 10 * run_length;
  bool in_loop = false;
  while (!in_loop && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    in_loop = fs::exists(log) && ft::ReadFile(log).find("[forecaster] step ") != std::string::npos;
  }
  ::kill(pid, in_loop ? SIGTERM : SIGKILL);
  const int code = ft::testing::WaitForTool(pid);
  const std::string said = ft::ReadFile(log);
  ASSERT_TRUE(in_loop) << "the second stage never logged a step:\n" << said;
  if (code == 143) {
    EXPECT_THAT(said, HasSubstr("by a signal, state saved"));
    EXPECT_TRUE(fs::exists(stopped / "state")) << "a stopped run saves its state";
  } else {
    EXPECT_EQ(code, 0) << "ended before the signal arrived, or failed:\n" << said;
  }
  const ft::testing::ToolResult resumed = ft::testing::RunBuiltTool(
      "train-forecaster", ft::testing::JoinArgs(Args(data, recipe, stopped)));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_TRUE(Weights(stopped) == expected);
}

}  // namespace
