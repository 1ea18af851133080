#pragma once
// The point-tracker interface of the benchmark (docs/tapvid.md): from the T frames of one
// true future (a video) and its frame-0 query grid, a tracker returns where each query point
// is at every frame and whether it is visible there.
//
// Contract (checked by PointTracker::Track, the public non-virtual entry point):
// - input: the T RGB frames (W x H) when the tracker needs them (null otherwise), the query
//   grid (Gy x Gx points at frame 0, pixel positions), T;
// - output: tracks float32 [T, Gy, Gx, 2] (x, y) pixels in the conventions of docs/format.md,
//   finite; visible uint8 [T, Gy, Gx], 1 visible, 0 occluded;
// - the same input gives the same output.
// A tracker object is used from one thread at a time; the runner makes one per worker thread.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/png.h"

namespace ft::benchmarks {

// One video to track. Pointers are non-owning and outlive the Track() call.
struct TrackInput {
  std::string split;                           // "eval-id"
  std::string scene_id;                        // "00003"
  int future = 0;                              // which true future the video shows
  const std::vector<Image8>* video = nullptr;  // T RGB frames, or null (needs_frames() false)
  int width = 0, height = 0;                   // W x H of the data's frames
  int frames = 0;                              // T
  int grid_y = 0, grid_x = 0;                  // Gy, Gx
  std::vector<float> query;                    // [Gy, Gx, 2] frame-0 positions, px
};

struct TrackOutput {
  std::vector<float> tracks;          // [T, Gy, Gx, 2]
  std::vector<std::uint8_t> visible;  // [T, Gy, Gx]
};

class PointTracker {
 public:
  virtual ~PointTracker() = default;
  PointTracker(const PointTracker&) = delete;
  PointTracker& operator=(const PointTracker&) = delete;

  // Tracks the query points through the video. Checks the input (frames present when needed)
  // and the output's sizes, finiteness and 0/1 visibility; throws ft::InputError for bad
  // inputs (an external file that does not fit) and ft::InternalError when the tracker breaks
  // the contract.
  TrackOutput Track(const TrackInput& input);

  // Whether Track() reads the video's frames (the split must keep them: --frames all).
  bool needs_frames() const { return DoNeedsFrames(); }

 protected:
  PointTracker() = default;

 private:
  virtual TrackOutput DoTrack(const TrackInput& input) = 0;
  virtual bool DoNeedsFrames() const { return true; }
};

// A tracker ready to run: what the point-tracking table reports of it and how to make it.
struct ResolvedTracker {
  std::string name;  // "static", "dis-flow", "external-tracker:cotracker3"
  std::string description;
  bool needs_frames = false;
  bool external = false;  // an external tracker's output (also gives a tracked-gt row)
  std::function<std::unique_ptr<PointTracker>()> make;  // once per worker thread
  // Checks what the tracker will read for one video before any work starts (external files
  // in full); throws ft::InputError. Default: nothing to check.
  std::function<void(const TrackInput&)> check_input = [](const TrackInput&) {};
};

}  // namespace ft::benchmarks
