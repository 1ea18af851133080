// Which method runs on which split: a method that reads frame 1 runs only where the split kept
// it (frames "all" with the rgb output); the reason otherwise names the method, the file, the
// split and the flag that keeps it. Methods reading only frame 0 run everywhere.
#include "benchmarks/methods/method_availability.h"

#include <gtest/gtest.h>

namespace ft::benchmarks {
namespace {

EvalSplit Split(const std::string& frames_kept, bool keeps_frame1) {
  EvalSplit s;
  s.name = "eval-ood";
  s.frames_kept = frames_kept;
  s.keeps_frame1 = keeps_frame1;
  return s;
}

ResolvedMethod Method(bool frame1) {
  ResolvedMethod m = NamedMethod("forecaster-2f");
  m.inputs.frame1 = frame1;
  return m;
}

TEST(MethodAvailability, FrameOneMethodsRunWhereTheSplitKeptIt) {
  EXPECT_EQ(NotRunReason(Method(true), Split("all", true)), "");
  EXPECT_EQ(NotRunReason(Method(true), Split("first", false)),
            "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split "
            "'eval-ood' was kept with --frames first (generate it with --frames all)");
  EXPECT_EQ(NotRunReason(Method(true), Split("none", false)),
            "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split "
            "'eval-ood' was kept with --frames none (generate it with --frames all)");
  EXPECT_EQ(NotRunReason(Method(true), Split("all", false)),
            "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split "
            "'eval-ood' was generated without the rgb output (generate it with --outputs "
            "listing rgb)");
}

TEST(MethodAvailability, FrameZeroMethodsRunEverywhere) {
  for (const char* kept : {"all", "first", "none"}) {
    EXPECT_EQ(NotRunReason(Method(false), Split(kept, false)), "") << kept;
  }
}

}  // namespace
}  // namespace ft::benchmarks
