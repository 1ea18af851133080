#pragma once
// `external-tracker:<name>=<dir>`: a point tracker's output on the true videos of a split kept
// with --frames all, read from files (docs/tapvid.md):
//   <dir>/<split>/<scene>/f<NNN>/tracks.npy    float32 [T, Gy, Gx, 2], (x, y) pixels
//   <dir>/<split>/<scene>/f<NNN>/visible.npy   uint8   [T, Gy, Gx], 1 visible, 0 occluded
//   <dir>/video.json                           optional: the tracker's video size and where
//                                              the data's frame lies in it (video_mapping.h)
// one folder per true future NNN = "%03d". Validated like external predictions (missing
// files, dtype, shape, NaN, a path out of <dir>: ft::InputError naming the file). It gives
// two things: a row of the point-tracking table (the tracker against the true tracks) and the
// forecasting method `tracked-gt:<name>`, the tracker's tracks of true futures 0..K-1 scored
// as K samples of the scene's futures (the cost of measuring through a tracker, read against
// the floor row).
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/forecaster_registry.h"
#include "benchmarks/point_tracker.h"

namespace ft::benchmarks {

// How the spec starts, and the name of its forecasting row.
inline constexpr char kExternalTrackerPrefix[] = "external-tracker:";
inline constexpr char kTrackedGtPrefix[] = "tracked-gt:";

// The folder of one future's files: <dir>/<split>/<scene>/f<NNN>.
std::filesystem::path ExternalTrackDir(const std::filesystem::path& dir, const std::string& split,
                                       const std::string& scene_id, int future);

// Reads and validates the tracker's output for the video `input` describes, mapped to the
// data's pixels.
TrackOutput ReadExternalTrack(const std::filesystem::path& dir, const TrackInput& input);

class ExternalTracker final : public PointTracker {
 public:
  explicit ExternalTracker(std::filesystem::path dir) : dir_(std::move(dir)) {}

 private:
  TrackOutput DoTrack(const TrackInput& input) override { return ReadExternalTrack(dir_, input); }
  bool DoNeedsFrames() const override { return false; }

  std::filesystem::path dir_;
};

// The point-tracking rows of every external-tracker spec among `method_specs`, in order.
std::vector<ResolvedTracker> ExternalTrackers(const std::vector<std::string>& method_specs);

// The registry entry `external-tracker:<name>=<dir>` (resolve gets "<name>=<dir>"): the
// forecasting method tracked-gt:<name>. K (--samples) must not exceed the split's true
// futures F; every file is checked before any work starts.
MethodFactory ExternalTrackerMethod();

}  // namespace ft::benchmarks
