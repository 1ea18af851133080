#include "benchmarks/scoring/method_scoring.h"

#include <chrono>

namespace ft::benchmarks {

namespace {

metrics::TrackSetView View(const float* data, std::int64_t k, const EvalScene& s) {
  metrics::TrackSetView v;
  v.data = data;
  v.num_samples = k;
  v.num_frames = s.frames();
  v.grid_h = s.grid_y();
  v.grid_w = s.grid_x();
  return v;
}

}  // namespace

MethodScore ScoreMethod(const EvalSplit& split, const ResolvedMethod& method,
                        const std::vector<ScenePrediction>& predictions,
                        const metrics::MetricSuiteOptions& suite) {
  MethodScore ms;
  ms.name = method.name;
  ms.spec = method.spec;
  ms.description = method.description;
  ms.privileged = method.privileged();
  ms.floor = method.is_floor(split.engine);

  // this method's samples of every scene, against the true futures
  std::vector<NpyArray> samples;
  std::vector<metrics::SceneTracks> scenes;
  for (const ScenePrediction& p : predictions) samples.push_back(p.cache.Read());
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const EvalScene& scene = split.scenes[predictions[i].scene];
    metrics::SceneTracks st;
    st.pred = View(samples[i].Data<float>(), samples[i].shape[0], scene);
    st.gt = View(scene.tracks.Data<float>(), scene.futures(), scene);
    st.objects = scene.objects.data();
    scenes.push_back(st);
  }

  // the split's numbers, then each scene's
  const auto start = std::chrono::steady_clock::now();
  std::vector<metrics::MetricSuiteResult> per_scene;
  ms.metrics = metrics::ComputeMetricSuite(scenes, suite, &per_scene);
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const ScenePrediction& p = predictions[i];
    SceneScore sc;
    sc.id = split.scenes[p.scene].id;
    sc.metrics = per_scene[i];
    sc.predict_seconds = p.seconds;
    sc.cached = p.cached;
    sc.samples = p.cache.samples_path();
    ms.predict_seconds += sc.predict_seconds;
    ms.cached_scenes += sc.cached ? 1 : 0;
    ms.scenes.push_back(sc);
  }
  ms.score_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ms;
}

}  // namespace ft::benchmarks
