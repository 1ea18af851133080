#pragma once
// What the HTML report draws of a split: for its first few scenes frame 0, the true future 0
// and sample 0 of every method, each as every stride-th track in both directions of the grid
// (at most 11 per side).
#include <string>
#include <vector>

#include "benchmarks/runner/benchmark_result.h"
#include "dataset/manifest.h"

namespace ft::reports {

// Sample 0 of a few tracks of one scene, for pictures: [T, points, 2] px.
struct TrackPicture {
  std::vector<float> xy;
};

// What the HTML report draws for one scene.
struct ScenePicture {
  std::string id;
  std::string image_png;  // frame 0, PNG bytes
  int width = 0;
  int height = 0;
  int frames = 0;
  int points = 0;                     // tracks drawn
  TrackPicture truth;                 // true future 0
  std::vector<TrackPicture> methods;  // per MethodScore, same order
  // the scene's page in the split's viewer, relative to the leaderboard's folder; "" when no
  // viewer has been written for the dataset (viewer/viewer_layout.h)
  std::string viewer_link;
};

// The pictures of the first `count` scenes of `split`, read from the dataset `data` (frame 0,
// the true futures) and from each method's cached samples (SceneScore::samples, `samples`
// per scene). Throws ft::InputError / ft::IoError naming a file that cannot be read.
std::vector<ScenePicture> SplitPictures(const dataset::Manifest& data,
                                        const benchmarks::SplitScore& split, int samples,
                                        int count);

}  // namespace ft::reports
