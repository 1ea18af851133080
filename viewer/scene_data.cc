#include "viewer/scene_data.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/base64.h"
#include "core/error.h"
#include "dataset/layout.h"
#include "metrics/point_tracks.h"
#include "viewer/field_images.h"
#include "viewer/track_codec.h"
#include "viewer/viewer_layout.h"

namespace ft::viewer {
namespace fs = std::filesystem;

namespace {

// The link from the viewer folder to a file of the scene (layout.h's relative path).
std::string Link(const dataset::SceneFiles& scene, const SceneContext& context,
                 const fs::path& relative) {
  return UrlOf(dataset::SceneDir(context.dataset_link, scene.split().name, scene.id()) / relative);
}

OrderedJson IdOrNull(const std::string& id) { return id.empty() ? OrderedJson() : OrderedJson(id); }

void WriteScript(const fs::path& path, const std::string& function, const OrderedJson& value) {
  WriteFileAtomic(path, DataScript(function, value));
}

// One future's data script and pictures; returns the script's link.
std::string WriteFuture(const dataset::SceneFiles& scene, const SceneContext& context,
                        const fs::path& data_dir, const NpyArray& tracks, const NpyArray& visible,
                        int f) {
  const dataset::SplitEntry& split = scene.split();
  const int T = split.frames, G = split.grid, W = split.width, H = split.height;
  const std::size_t entries = static_cast<std::size_t>(T) * G * G;
  const float* xy = tracks.Data<float>() + f * entries * 2;
  const std::uint8_t* vis = visible.Data<std::uint8_t>() + f * entries;
  const int shift = TrackQuantumShift(W, H);
  const metrics::PointTrackView view{xy, vis, T, G * G};
  const std::vector<std::uint8_t> moving = metrics::MovingPoints(view, 256.0 / W, 256.0 / H);

  OrderedJson j;
  j["scene"] = scene.id();
  j["future"] = f;
  j["shift"] = shift;
  j["tracks"] = Base64(QuantiseTracks(xy, entries * 2, W, H, shift));
  j["visible"] = Base64(PackBits(vis, entries));
  j["moving"] = Base64(PackBits(moving.data(), moving.size()));
  // the kept frames' pictures, in the dataset; null where they were not kept
  for (const char* output : {"rgb", "mask"}) {
    if (!split.has_frames() || !split.has_output(output)) {
      j[output] = nullptr;
      continue;
    }
    const bool rgb = std::string(output) == "rgb";
    OrderedJson links = OrderedJson::array();
    for (int t = 0; t < T; ++t) {
      links.push_back(
          Link(scene, context, rgb ? dataset::FrameRgbPath(f, t) : dataset::FrameMaskPath(f, t)));
    }
    j[output] = links;
  }
  j["depth"] = nullptr;
  if (split.has_output("depth")) {
    const FieldImage depth = DepthImage(scene.ReadDepth(f));
    WritePng(data_dir / FutureDepthImage(scene.id(), f), depth.image, PngWriteOptions{1});
    j["depth"] = {{"image", UrlOf(DataDir() / FutureDepthImage(scene.id(), f))},
                  {"near", depth.lo},
                  {"far", depth.hi}};
  }
  j["flow"] = nullptr;
  if (split.has_output("flow")) {
    const FieldImage flow = FlowImage(scene.ReadForwardFlow(f));
    WritePng(data_dir / FutureFlowImage(scene.id(), f), flow.image, PngWriteOptions{1});
    j["flow"] = {{"image", UrlOf(DataDir() / FutureFlowImage(scene.id(), f))}, {"max", flow.hi}};
  }
  j["collisions"] = split.has_output("events") ? scene.ReadEvents(f)["collisions"] : OrderedJson();
  WriteScript(data_dir / FutureScript(scene.id(), f), "ftViewer.future", j);
  return UrlOf(DataDir() / FutureScript(scene.id(), f));
}

}  // namespace

OrderedJson WithExactIntegers(const OrderedJson& value) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    return static_cast<double>(v) >= kExact ? OrderedJson(std::to_string(v)) : value;
  }
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    return std::fabs(static_cast<double>(v)) >= kExact ? OrderedJson(std::to_string(v)) : value;
  }
  if (value.is_array() || value.is_object()) {
    OrderedJson out = value;
    for (auto it = out.begin(); it != out.end(); ++it) *it = WithExactIntegers(*it);
    return out;
  }
  return value;
}

OrderedJson WriteSceneData(const dataset::SceneFiles& scene, const SceneContext& context,
                           const fs::path& data_dir) {
  const dataset::SplitEntry& split = scene.split();
  const OrderedJson scene_json = scene.ReadSceneJson();
  const NpyArray tracks = scene.ReadTracks();
  const NpyArray visible = scene.ReadVisible();
  const NpyArray query_objects = scene.ReadQueryObjects();
  const fs::path futures_dir = data_dir / FutureScript(scene.id(), 0).parent_path();
  std::error_code ec;
  fs::create_directories(futures_dir, ec);
  if (ec) throw IoError("cannot create '" + futures_dir.string() + "': " + ec.message());

  OrderedJson futures = OrderedJson::array();
  for (int f = 0; f < split.futures; ++f) {
    futures.push_back(WriteFuture(scene, context, data_dir, tracks, visible, f));
  }
  const std::string image = Link(scene, context, dataset::kImagePng);
  OrderedJson j;
  j["id"] = scene.id();
  j["index"] = scene.index();
  j["position"] = context.position;
  j["seed"] = std::to_string(scene.entry().seed);
  j["objects"] = scene.entry().objects;
  j["previous"] = IdOrNull(context.previous);
  j["next"] = IdOrNull(context.next);
  j["image"] = image;
  j["mask"] = Link(scene, context, dataset::kMaskPng);
  j["query_objects"] =
      Base64(std::string(reinterpret_cast<const char*>(query_objects.Data<std::uint8_t>()),
                         static_cast<std::size_t>(split.grid) * split.grid));
  j["futures"] = futures;
  j["scene"] = WithExactIntegers(scene_json);
  WriteScript(data_dir / SceneScript(scene.id()), "ftViewer.scene", j);
  return {{"id", scene.id()},
          {"index", scene.index()},
          {"objects", scene.entry().objects},
          {"thumb", image},
          {"script", UrlOf(DataDir() / SceneScript(scene.id()))}};
}

}  // namespace ft::viewer
