#include "benchmarks/methods/oracle_resim.h"

#include "core/error.h"
#include "render/rollout_renderer.h"
#include "sim/engine_registry.h"
#include "sim/future_rollout.h"

namespace ft::benchmarks {

namespace {

// The calling thread's renderer for a grid, shared by every oracle on the thread: an OSMesa
// context must be current while it renders, and a RolloutRenderer makes its own current only
// when it is created, so a thread keeps exactly one. Destroyed with the thread.
render::RolloutRenderer& ThreadRenderer(int grid_x, int grid_y) {
  thread_local std::unique_ptr<render::RolloutRenderer> renderer;
  if (renderer == nullptr || renderer->options().tracks.grid_x != grid_x ||
      renderer->options().tracks.grid_y != grid_y) {
    renderer.reset();  // the old context goes before the new one is made current
    render::RolloutRendererOptions options;
    options.tracks.grid_x = grid_x;
    options.tracks.grid_y = grid_y;
    renderer = std::make_unique<render::RolloutRenderer>(options);
  }
  return *renderer;
}

}  // namespace

OracleResimMethod::OracleResimMethod(const std::string& engine)
    : engine_(sim::MakeEngine(engine)) {}

OracleResimMethod::~OracleResimMethod() = default;

std::vector<float> OracleResimMethod::DoPredict(const ForecastInput& input) {
  FT_CHECK_MSG(input.scene != nullptr,
               "oracle-resim: the runner gives privileged methods the true scene");
  const scenes::SceneSpec& scene = *input.scene;
  if (scene.timing.frames != input.frames) {
    throw InputError("oracle-resim: scene " + input.split + "/" + input.scene_id +
                     ": scene.json has " + std::to_string(scene.timing.frames) +
                     " frames, the tracks " + std::to_string(input.frames));
  }
  render::RolloutRenderer& renderer = ThreadRenderer(input.grid_x, input.grid_y);
  renderer.BeginScene(scene);

  // K fresh futures from a seed stream disjoint from the ground truth's
  const std::uint64_t offset = kOracleStreamBase * (1 + input.seed % 1024);
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(input.OutputFloats()));
  for (int k = 0; k < input.samples; ++k) {
    const sim::FutureRollout r =
        sim::RollOutFuture(*engine_, scene, k, sim::RolloutLimits{}, 100, offset);
    const render::Tracks tracks = renderer.ComputeTracks(r.trajectory);  // nothing rendered
    FT_CHECK(tracks.xy.size() ==
             static_cast<std::size_t>(input.frames) * input.grid_y * input.grid_x * 2);
    out.insert(out.end(), tracks.xy.begin(), tracks.xy.end());
  }
  return out;
}

MethodFactory OracleMethod(const std::string& engine) {
  MethodFactory f;
  f.role = MethodRole::kPrivileged;  // reads the true scene
  f.rank = 3;
  f.in_default = true;
  f.resolve = [engine](const std::string&, const MethodContext&) {
    ResolvedMethod m = NamedMethod("oracle-resim:" + engine);
    sim::MakeEngine(engine);  // fails here, not on a worker, if it is not compiled in
    m.make = [engine] { return std::make_unique<OracleResimMethod>(engine); };
    m.is_floor = [engine](const std::string& data_engine) { return data_engine == engine; };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
