// Two generate-dataset processes started on one root at random offsets, as people start the
// same job twice: 20 trials, the later ones with the two writers on one shard while another
// shard runs beside them. In every trial at most one writer of a part succeeds while the other
// runs; a refused writer exits 2 naming the root and the holder and prints nothing else; the
// dataset verifies and equals a single run's bytes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "tests/support/subprocess.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

std::vector<std::string> Args(const fs::path& out, const std::string& shard = "") {
  std::vector<std::string> args{
      "--out",     out.string(), "--split",   "eval-id", "--scenes",     "4",
      "--futures", "3",          "--frames",  "first",   "--grid",       "8",
      "--seed",    "11",         "--threads", "1",       "--resolution", "64"};
  if (!shard.empty()) args.insert(args.end(), {"--shard", shard});
  return args;
}

struct Writer {
  pid_t pid = -1;
  fs::path log;
  int code = -1;
  std::string output;
};

Writer Start(const std::vector<std::string>& args, const fs::path& log) {
  Writer w;
  w.log = log;
  w.pid = ft::testing::SpawnBuiltTool("generate-dataset", args, log.string());
  return w;
}

void Finish(Writer* w) {
  w->code = ft::testing::WaitForTool(w->pid);
  w->output = ft::ReadFile(w->log);
}

// Two writers of one part: at most one succeeds while the other runs. A refused one exits 2
// naming the root and the other as the holder, having printed nothing else; when both
// succeed they ran one after the other, and the second found the dataset complete.
void CheckPair(const Writer& a, const Writer& b, const fs::path& root, int* refused) {
  int n = 0;
  for (const auto& [w, other] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    ASSERT_TRUE(w->code == 0 || w->code == 2) << w->code << ": " << w->output;
    if (w->code != 2) continue;
    ++n;
    EXPECT_THAT(w->output, HasSubstr("'" + root.string() + "' is being written by another"));
    EXPECT_THAT(w->output, HasSubstr("pid " + std::to_string(other->pid) + " on host"));
    EXPECT_EQ(std::count(w->output.begin(), w->output.end(), '\n'), 1) << w->output;
  }
  EXPECT_LT(n, 2) << a.output << b.output;
  if (n == 0) {
    EXPECT_TRUE(a.output.find("nothing generated") != std::string::npos ||
                b.output.find("nothing generated") != std::string::npos)
        << a.output << b.output;
  }
  *refused += n;
}

TEST(TwoWritersTest, OneWriterPerPartAndTheDatasetEqualsASingleRun) {
  ft::test_support::TempDir dir("two_writers");
  const fs::path reference = dir.path() / "reference";
  const auto t0 = Clock::now();
  const auto ref =
      ft::testing::RunBuiltTool("generate-dataset", ft::testing::JoinArgs(Args(reference)));
  const auto full = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const auto expected = ft::test_support::ReadTree(reference);

  std::mt19937 rng(20261224);
  std::uniform_int_distribution<long> offset_ms(0, full.count());
  int refused = 0;
  const int trials = 20, sharded_from = 14;
  for (int t = 0; t < trials; ++t) {
    SCOPED_TRACE("trial " + std::to_string(t));
    const fs::path root = dir.path() / ("trial" + std::to_string(t));
    const bool sharded = t >= sharded_from;
    const std::string part = sharded ? "0/2" : "";
    const auto offset = std::chrono::milliseconds(offset_ms(rng));
    Writer a = Start(Args(root, part), dir.path() / "a.log"), beside;
    if (sharded) beside = Start(Args(root, "1/2"), dir.path() / "c.log");
    std::this_thread::sleep_for(offset);
    Writer b = Start(Args(root, part), dir.path() / "b.log");
    Finish(&a);
    Finish(&b);
    CheckPair(a, b, root, &refused);
    if (sharded) {
      Finish(&beside);
      EXPECT_EQ(beside.code, 0) << beside.output;  // another shard runs beside them
      const auto merge = ft::testing::RunBuiltTool("generate-dataset", "merge " + root.string());
      ASSERT_EQ(merge.code, 0) << merge.output;
    }
    const auto verify = ft::testing::RunBuiltTool("generate-dataset", "verify " + root.string());
    EXPECT_EQ(verify.code, 0) << verify.output;
    EXPECT_EQ(ft::test_support::TreeDifferences(expected, ft::test_support::ReadTree(root)), "");
    fs::remove_all(root);
  }
  std::printf("%d of %d trials had a writer refused (run %lld ms, offsets 0..%lld ms)\n", refused,
              trials, static_cast<long long>(full.count()), static_cast<long long>(full.count()));
  EXPECT_GT(refused, trials / 4);  // the offsets make most trials overlap
}

}  // namespace
