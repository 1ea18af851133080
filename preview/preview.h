#pragma once
// Previews of a generated scene, for people: an MP4 of one future with its visible tracks
// drawn over the frames, and a PNG of every trajectory of that future over frame 0. Track
// colour runs blue -> purple -> pink with time, as in the paper's figures.
#include <filesystem>

namespace ft::preview {

struct PreviewOptions {
  int future = 0;     // which future to draw
  int stride = 2;     // draw every stride-th grid point in each direction
  int scale = 2;      // upscaling of the 256 px frames for legibility
  double fps = 12.0;  // video frame rate
};

struct PreviewFiles {
  std::filesystem::path video;         // <out>/preview_f<future>.mp4
  std::filesystem::path trajectories;  // <out>/trajectories_f<future>.png
  std::filesystem::path flow;          // <out>/flow_f<future>.mp4, when the split has flow
};

// Reads the scene folder ROOT/<split>/<scene> of a dataset through its manifest (image.png,
// tracks.npy, visible.npy and the future's frames when they were kept; without them the video
// shows the tracks over frame 0) and writes the previews into `out_dir` (created if missing).
// When the split has the events output the video marks each collision; with the flow output
// a second video shows the forward flow as colour (preview_overlays.h).
// Throws ft::InputError naming the file when SCENE_DIR is not a scene of a dataset or the
// future does not exist.
PreviewFiles WritePreview(const std::filesystem::path& scene_dir,
                          const std::filesystem::path& out_dir, const PreviewOptions& options);

}  // namespace ft::preview
