// The velocity law measured end to end on generated data: over the first frame, an object in
// free flight moves horizontally by v / fps, so (x1 - x0) * fps + x0 must be uniform on
// [-4, 4] in x and y (v = U([-4,-4,0], [4,4,0]) - (x, y, 0)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/json_io.h"
#include "core/npy.h"
#include "generator/generator.h"
#include "sim/engine_registry.h"
#include "tests/support/statistics.h"
#include "tests/support/temp_tree.h"

namespace ft::generator {
namespace {

using ft::testing::KsCritical;
using ft::testing::KsUniform;

class VelocityLawTest : public ::testing::TestWithParam<std::string> {};

TEST_P(VelocityLawTest, FirstFrameHorizontalVelocityPlusPositionIsUniform) {
  if (!sim::Engines().Contains(GetParam())) GTEST_SKIP() << GetParam() << " not built";
  test_support::TempDir dir("velocity_law");
  GenerateConfig c;
  c.out = dir.path();
  c.split = "stats";
  c.scenes = 40;
  c.futures = 16;
  c.engine = GetParam();
  c.seed = 3;
  c.frames = dataset::FramesKept::kNone;
  c.threads = 2;
  GenerateDataset(c);

  const Json manifest = ReadJsonFile(dir.path() / "dataset.json");
  const double fps = 12.0;
  std::vector<double> ux, uy;
  int excluded = 0, total = 0;
  for (const auto& scene : manifest["splits"]["stats"]["scenes"]) {
    const auto scene_dir = dir.path() / "stats" / scene["id"].get<std::string>();
    const NpyArray poses = ReadNpy(scene_dir / "poses.npy");
    const int f_count = static_cast<int>(poses.shape[0]),
              t_count = static_cast<int>(poses.shape[1]), n = static_cast<int>(poses.shape[2]);
    const float* p = poses.Data<float>();
    auto at = [&](int f, int t, int i, int k) {
      return static_cast<double>(p[((static_cast<std::size_t>(f) * t_count + t) * n + i) * 7 + k]);
    };
    for (int f = 0; f < f_count; ++f) {
      for (int i = 0; i < n; ++i) {
        ++total;
        // free flight over frame 0 -> 1: the drop is g t^2 / 2 up to the integrator's error
        // (|error| <= g t dt / 2 = 0.0017 m); a contact during the frame changes it more
        const double t1 = 1.0 / fps;
        const double dz_free = -10.0 * t1 * t1 / 2;
        if (std::abs(at(f, 1, i, 2) - at(f, 0, i, 2) - dz_free) > 10.0 * t1 / 240 / 2 + 1e-4) {
          ++excluded;
          continue;
        }
        ux.push_back((at(f, 1, i, 0) - at(f, 0, i, 0)) * fps + at(f, 0, i, 0));
        uy.push_back((at(f, 1, i, 1) - at(f, 0, i, 1)) * fps + at(f, 0, i, 1));
      }
    }
  }
  ASSERT_GT(ux.size(), 2000u);
  EXPECT_LT(excluded, total / 10) << "most objects fly freely during the first frame";
  const double critical = KsCritical(ux.size());
  EXPECT_LT(KsUniform(ux, -4, 4), critical);
  EXPECT_LT(KsUniform(uy, -4, 4), critical);
  // a glancing side contact can pass the vertical filter; such outliers stay rare
  const auto outside =
      std::count_if(ux.begin(), ux.end(), [](double u) { return u < -4 - 1e-3 || u > 4 + 1e-3; });
  EXPECT_LT(outside, static_cast<long>(ux.size() / 200));
}

INSTANTIATE_TEST_SUITE_P(Engines, VelocityLawTest, ::testing::Values("bullet", "ode"));

}  // namespace
}  // namespace ft::generator
