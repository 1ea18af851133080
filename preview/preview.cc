#include "preview/preview.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/npy.h"
#include "dataset/layout.h"
#include "dataset/scene_files.h"
#include "preview/preview_overlays.h"

namespace ft::preview {
namespace fs = std::filesystem;

namespace {

// Blue -> purple -> pink as s goes 0 -> 1 (BGR, for OpenCV).
cv::Scalar TimeColour(double s) {
  const double blue[3] = {230, 80, 40}, purple[3] = {200, 40, 140}, pink[3] = {180, 105, 255};
  const double* a = s < 0.5 ? blue : purple;
  const double* b = s < 0.5 ? purple : pink;
  const double u = s < 0.5 ? s * 2 : (s - 0.5) * 2;
  return cv::Scalar(a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u);
}

// An image of the dataset as OpenCV's BGR matrix.
cv::Mat ToBgr(const Image8& im) {
  cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

struct TrackArrays {
  NpyArray xy, visible;
  int futures = 0, frames = 0, gy = 0, gx = 0;

  cv::Point2d At(int f, int t, int y, int x, double scale) const {
    const float* p =
        xy.Data<float>() + ((((static_cast<std::size_t>(f) * frames + t) * gy + y) * gx + x) * 2);
    return {p[0] * scale, p[1] * scale};
  }
  bool Visible(int f, int t, int y, int x) const {
    return visible.Data<std::uint8_t>()[((static_cast<std::size_t>(f) * frames + t) * gy + y) * gx +
                                        x] != 0;
  }
};

// The scene at ROOT/<split>/<id>, as its dataset's manifest lists it.
dataset::SceneFiles OpenScene(const fs::path& scene_dir) {
  fs::path dir = fs::absolute(scene_dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // a trailing '/'
  const fs::path root = dir.parent_path().parent_path();
  const std::string split = dir.parent_path().filename().string(), id = dir.filename().string();
  if (!fs::is_regular_file(dataset::ManifestPath(root))) {
    throw InputError("preview::WritePreview(): '" + scene_dir.string() +
                     "' is not a scene folder of a dataset (expected ROOT/<split>/<scene> with "
                     "ROOT/" +
                     dataset::kManifestJson + ")");
  }
  const dataset::Manifest manifest = dataset::Manifest::Read(root);
  const dataset::SplitEntry& entry = manifest.Split(split);
  for (const dataset::SceneEntry& s : entry.scenes) {
    if (s.id == id) return dataset::SceneFiles(root, entry, s);
  }
  throw InputError("preview::WritePreview(): " + manifest.path().string() + " lists no scene '" +
                   id + "' in split '" + split + "'");
}

// An MP4 written under a temporary name and renamed into place by Commit().
class Mp4 {
 public:
  Mp4(const fs::path& path, double fps, cv::Size size)
      : path_(path), tmp_(TemporarySibling(path).replace_extension(".mp4")) {
    writer_.open(tmp_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
    if (!writer_.isOpened()) {
      throw IoError("preview::WritePreview(): OpenCV cannot write MP4 video '" + path_.string() +
                    "'");
    }
  }
  ~Mp4() {
    if (!committed_) {
      writer_.release();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  void write(const cv::Mat& frame) { writer_.write(frame); }
  void Commit() {
    writer_.release();
    std::error_code ec;
    fs::rename(tmp_, path_, ec);
    if (ec) throw IoError("preview::WritePreview(): cannot rename into '" + path_.string() + "'");
    committed_ = true;
  }

 private:
  fs::path path_, tmp_;
  cv::VideoWriter writer_;
  bool committed_ = false;
};

TrackArrays LoadTracks(const dataset::SceneFiles& scene) {
  TrackArrays a;
  a.xy = scene.ReadTracks();
  a.visible = scene.ReadVisible();
  const auto& s = a.xy.shape;
  a.futures = static_cast<int>(s[0]);
  a.frames = static_cast<int>(s[1]);
  a.gy = static_cast<int>(s[2]);
  a.gx = static_cast<int>(s[3]);
  return a;
}

}  // namespace

PreviewFiles WritePreview(const fs::path& scene_dir, const fs::path& out_dir,
                          const PreviewOptions& o) {
  const dataset::SceneFiles scene = OpenScene(scene_dir);
  scene.CheckExists();
  const TrackArrays tracks = LoadTracks(scene);
  if (o.future < 0 || o.future >= tracks.futures) {
    throw InputError("preview::WritePreview(): future " + std::to_string(o.future) +
                     " does not exist in '" + scene_dir.string() + "' (it has " +
                     std::to_string(tracks.futures) + ")");
  }
  if (o.stride < 1 || o.scale < 1)
    throw InputError("preview::WritePreview(): stride and scale must be >= 1");
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw IoError("preview::WritePreview(): cannot create '" + out_dir.string() + "'");

  const cv::Mat image = ToBgr(scene.ReadImage());
  cv::Mat frame0 = image.clone();
  cv::resize(frame0, frame0, cv::Size(), o.scale, o.scale, cv::INTER_NEAREST);
  char name[64];
  const int f = o.future, T = tracks.frames;

  // every trajectory over frame 0: segments coloured by time, drawn where visible
  PreviewFiles files;
  cv::Mat still = frame0.clone();
  for (int y = 0; y < tracks.gy; y += o.stride) {
    for (int x = 0; x < tracks.gx; x += o.stride) {
      for (int t = 1; t < T; ++t) {
        if (!tracks.Visible(f, t, y, x) || !tracks.Visible(f, t - 1, y, x)) continue;
        cv::line(still, tracks.At(f, t - 1, y, x, o.scale), tracks.At(f, t, y, x, o.scale),
                 TimeColour(static_cast<double>(t) / (T - 1)), 1, cv::LINE_AA);
      }
    }
  }
  std::snprintf(name, sizeof name, "trajectories_f%03d.png", f);
  files.trajectories = out_dir / name;
  std::vector<unsigned char> png;
  cv::imencode(".png", still, png);
  WriteFileAtomic(files.trajectories, png.data(), png.size());

  // the video: each frame with the tracks' recent history (last 6 frames) and current points
  // with events, each collision is marked for three frames from the frame it happened in
  const bool events = scene.split().has_output("events");
  const OrderedJson collisions = events ? scene.ReadEvents(f) : OrderedJson();
  std::snprintf(name, sizeof name, "preview_f%03d.mp4", f);
  files.video = out_dir / name;
  Mp4 video(files.video, o.fps, frame0.size());
  for (int t = 0; t < T; ++t) {
    cv::Mat img = scene.HasFrame(f, t) ? ToBgr(scene.ReadFrameRgb(f, t)) : image.clone();
    cv::resize(img, img, cv::Size(), o.scale, o.scale, cv::INTER_NEAREST);
    for (int y = 0; y < tracks.gy; y += o.stride) {
      for (int x = 0; x < tracks.gx; x += o.stride) {
        for (int k = std::max(1, t - 6); k <= t; ++k) {
          if (tracks.Visible(f, k, y, x) && tracks.Visible(f, k - 1, y, x)) {
            cv::line(img, tracks.At(f, k - 1, y, x, o.scale), tracks.At(f, k, y, x, o.scale),
                     TimeColour(static_cast<double>(k) / (T - 1)), 1, cv::LINE_AA);
          }
        }
        if (tracks.Visible(f, t, y, x)) {
          cv::circle(img, tracks.At(f, t, y, x, o.scale), 2,
                     TimeColour(static_cast<double>(t) / (T - 1)), cv::FILLED, cv::LINE_AA);
        }
      }
    }
    if (events) MarkCollisions(collisions, t, o.scale, &img);
    video.write(img);
  }
  video.Commit();

  // with flow, the forward flow of every frame as colour (one scale for the whole video)
  if (scene.split().has_output("flow")) {
    const NpyArray flow = scene.ReadForwardFlow(f);
    const int w = image.cols, h = image.rows;
    const std::size_t per_frame = static_cast<std::size_t>(w) * h * 2;
    const double max = generator::MaxFlowMagnitude(flow.Data<float>(), flow.NumElements() / 2);
    std::snprintf(name, sizeof name, "flow_f%03d.mp4", f);
    files.flow = out_dir / name;
    Mp4 flow_video(files.flow, o.fps, frame0.size());
    for (int t = 0; t < T; ++t) {
      cv::Mat img = FlowToBgr(flow.Data<float>() + t * per_frame, w, h, max);
      cv::resize(img, img, cv::Size(), o.scale, o.scale, cv::INTER_NEAREST);
      if (events) MarkCollisions(collisions, t, o.scale, &img);
      flow_video.write(img);
    }
    flow_video.Commit();
  }
  return files;
}

}  // namespace ft::preview
