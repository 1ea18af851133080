#include "scenes/scene_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "scenes/overlap.h"
#include "tests/support/statistics.h"

namespace ft::scenes {
namespace {

// Chi-square statistic of observed counts against equal expected frequencies.
template <typename Map>
double ChiSquareUniform(const Map& counts, int categories) {
  double total = 0;
  for (const auto& [k, c] : counts) total += c;
  const double expected = total / categories;
  double chi2 = 0;
  for (const auto& [k, c] : counts) chi2 += (c - expected) * (c - expected) / expected;
  chi2 += (categories - static_cast<int>(counts.size())) * expected;  // empty categories
  return chi2;
}

// p = 0.001 critical values
constexpr double kChi2Df1 = 10.83, kChi2Df2 = 13.82, kChi2Df7 = 24.32;
using ft::testing::KsCritical;
using ft::testing::KsUniform;

class SceneStatisticsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const PresetConfig config = PresetByName("movi-a");
    for (int i = 0; i < 3000; ++i)
      scenes_.push_back(SampleScene(config, SceneSeed(11, "stats", i)));
  }
  static std::vector<SceneSpec> scenes_;
};
std::vector<SceneSpec> SceneStatisticsTest::scenes_;

TEST_F(SceneStatisticsTest, ObjectCountIsUniformOn3To10) {
  std::map<int, int> counts;
  for (const auto& s : scenes_) {
    ASSERT_GE(s.objects.size(), 3u);
    ASSERT_LE(s.objects.size(), 10u);
    ++counts[static_cast<int>(s.objects.size())];
  }
  EXPECT_LT(ChiSquareUniform(counts, 8), kChi2Df7);
}

TEST_F(SceneStatisticsTest, ShapeSizeMaterialColourFrequencies) {
  std::map<std::string, int> shapes, sizes, materials, colours;
  for (const auto& s : scenes_) {
    for (const auto& o : s.objects) {
      ++shapes[ShapeName(o.shape)];
      ++sizes[o.size_label];
      ++materials[o.material.name];
      ++colours[o.color_name];
      // each attribute carries the preset's numbers
      EXPECT_EQ(o.scale, o.size_label == "small" ? 0.7 : 1.4);
      if (o.material.name == "metal") {
        EXPECT_EQ(o.material.friction, 0.4);
        EXPECT_EQ(o.material.restitution, 0.3);
        EXPECT_EQ(o.material.density, 2.7);
      } else {
        EXPECT_EQ(o.material.name, "rubber");
        EXPECT_EQ(o.material.friction, 0.8);
        EXPECT_EQ(o.material.restitution, 0.7);
        EXPECT_EQ(o.material.density, 1.1);
      }
      EXPECT_NEAR(o.mass, UnitVolume(o.shape) * o.material.density * std::pow(o.scale, 3), 1e-12);
    }
  }
  EXPECT_EQ(shapes.size(), 3u);
  EXPECT_LT(ChiSquareUniform(shapes, 3), kChi2Df2);
  EXPECT_LT(ChiSquareUniform(sizes, 2), kChi2Df1);
  EXPECT_LT(ChiSquareUniform(materials, 2), kChi2Df1);
  EXPECT_EQ(colours.size(), 8u);
  EXPECT_LT(ChiSquareUniform(colours, 8), kChi2Df7);
}

TEST_F(SceneStatisticsTest, PlacementStaysInTheBoxWithoutContacts) {
  for (const auto& s : scenes_) {
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const ObjectSpec& o = s.objects[i];
      const Eigen::Vector3d half = RotatedAabbHalfExtents(o.shape, o.scale, o.rotation);
      EXPECT_TRUE(((o.position - half).array() >= Eigen::Array3d(-5, -5, 1) - 1e-12).all());
      EXPECT_TRUE(((o.position + half).array() <= Eigen::Array3d(5, 5, 5) + 1e-12).all());
      for (std::size_t j = 0; j < i; ++j) {
        const ObjectSpec& p = s.objects[j];
        EXPECT_FALSE(ShapesOverlap({o.shape, o.mesh.get(), o.scale, o.position, o.rotation},
                                   {p.shape, p.mesh.get(), p.scale, p.position, p.rotation}));
      }
    }
  }
}

TEST_F(SceneStatisticsTest, PositionsAndRotationsAreUniform) {
  std::vector<double> x, rot_z;
  for (const auto& s : scenes_) {
    for (const auto& o : s.objects) {
      // small spheres have a fixed AABB, so their x is uniform on [-5 + 0.35, 5 - 0.35]
      if (o.shape == Shape::kSphere && o.size_label == "small") x.push_back(o.position.x());
      // a uniform rotation sends the local z axis to a uniform point of the sphere:
      // its world z component is uniform on [-1, 1]
      rot_z.push_back((o.rotation * Eigen::Vector3d::UnitZ()).z());
    }
  }
  // placement rejection slightly favours free space, but x stays close to uniform
  EXPECT_LT(KsUniform(x, -4.65, 4.65), 3 * KsCritical(x.size()));
  EXPECT_LT(KsUniform(rot_z, -1, 1), KsCritical(rot_z.size()));
}

TEST_F(SceneStatisticsTest, CameraAndLightsAreJitteredByUnitCubes) {
  std::vector<double> cx;
  for (const auto& s : scenes_) {
    const Eigen::Vector3d d = s.camera.position - Eigen::Vector3d(7.48113, -6.50764, 5.34367);
    EXPECT_TRUE((d.array() >= 0).all() && (d.array() < 1).all());
    cx.push_back(d.x());
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].name, "sun");
  }
  EXPECT_LT(KsUniform(cx, 0, 1), KsCritical(cx.size()));
}

TEST(SceneSamplerTest, VelocityLawIsUniformMinusPosition) {
  const SceneSpec scene = SampleScene(PresetByName("movi-a"), 99);
  std::vector<double> ux, uy;
  for (int f = 0; f < 2000; ++f) {
    const InitialVelocities v = SampleVelocities(scene, FutureSeed(scene.seed, f));
    ASSERT_EQ(v.size(), scene.objects.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(v[i].z(), 0.0);
      ux.push_back(v[i].x() + scene.objects[i].position.x());
      uy.push_back(v[i].y() + scene.objects[i].position.y());
    }
  }
  EXPECT_LT(KsUniform(ux, -4, 4), KsCritical(ux.size()));
  EXPECT_LT(KsUniform(uy, -4, 4), KsCritical(uy.size()));
}

TEST(SceneSamplerTest, SameSeedSameSceneDifferentSeedDifferentScene) {
  const PresetConfig c = PresetByName("movi-a");
  const SceneSpec a = SampleScene(c, 5), b = SampleScene(c, 5), d = SampleScene(c, 6);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].position, b.objects[i].position);
    EXPECT_EQ(a.objects[i].rotation.coeffs(), b.objects[i].rotation.coeffs());
  }
  EXPECT_NE(a.objects[0].position, d.objects[0].position);
}

TEST(SceneSamplerTest, CrowdedConfigsResampleTheWholeSceneAndCountIt) {
  PresetConfig c = PresetByName("movi-a");
  c.spawn_min = {-3, -3, 1};
  c.spawn_max = {3, 3, 3};
  c.min_objects = c.max_objects = 7;
  c.max_placement_tries = 3;
  int resampled = 0;
  for (int i = 0; i < 20; ++i) resampled += SampleScene(c, i).placement_attempt > 0;
  EXPECT_GT(resampled, 0);
  c.spawn_max = {-1.5, -1.5, 1.5};  // smaller than a large object: impossible
  c.max_scene_attempts = 3;
  EXPECT_THROW(SampleScene(c, 0), InputError);
}

}  // namespace
}  // namespace ft::scenes
