#pragma once
// FVMD and FVMD(S): Fréchet Video Motion Distance between predicted and ground-truth
// futures, on exact track grids (see fvmd_features.h for the features and
// frechet_distance.h for the distance). Units: squared histogram units (dimensionless);
// 0 when the motion statistics match, larger is worse.
//   fvmd   = FD(all predicted clips of all scenes, all ground-truth clips of all scenes)
//   fvmd_s = mean over scenes of FD(the scene's predicted clips, its ground-truth clips)
// Scene s is pred[s] against gt[s]; the sample counts K may differ, T, Gy, Gx may not.
#include <limits>
#include <vector>

#include "metrics/fvmd_features.h"
#include "metrics/track_set.h"

namespace ft::metrics {

struct FvmdOptions {
  FvmdAccel accel = FvmdAccel::kReference;  // acceleration variant of the features
  int threads = 0;                          // worker threads, <= 0: all cores
  bool global = true;                       // compute fvmd
  bool per_scene = true;                    // compute fvmd_s (and per_scene)
};

struct FvmdResult {
  double fvmd = std::numeric_limits<double>::quiet_NaN();    // NaN unless options.global
  double fvmd_s = std::numeric_limits<double>::quiet_NaN();  // NaN unless options.per_scene
  std::vector<double> per_scene;  // FD of each scene (empty unless options.per_scene)
};

// Both FVMD variants from one feature pass. Per scene and side, the features are reduced to
// moments as soon as they are computed (memory stays bounded by a few scenes), scenes' FDs run
// in parallel, and the pooled moments for fvmd are merged in scene order, so results are
// identical for any thread count. Sets with fewer clips than feature dimensions take the
// exact low-rank route of FrechetDistance(FeatureMatrix, ...). Needs
// T >= 16, Gy, Gx >= 4, and at least 2 clips per set compared (K * (T - 15) >= 2).
// Throws ft::InputError on a contract violation.
FvmdResult ComputeFvmd(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
                       const FvmdOptions& options = {});

// fvmd alone (see ComputeFvmd()).
double Fvmd(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
            FvmdAccel accel = FvmdAccel::kReference, int threads = 0);

// fvmd_s alone (see ComputeFvmd()).
double FvmdS(const std::vector<TrackSetView>& pred, const std::vector<TrackSetView>& gt,
             FvmdAccel accel = FvmdAccel::kReference, int threads = 0);

}  // namespace ft::metrics
