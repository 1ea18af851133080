# ft::benchmarks: evaluation glue between the data and the metrics, one library in folders by
# concern (docs/architecture.md):
#   methods/   the forecasting-method interface (ForecastMethod), its closed registry and one
#              file per method, each with its registry entry
#   tracking/  point tracking: the tracker interface, the trackers, their registry, the scoring
#              of tracks and the tracked-gt forecasting rows
#   external/  a user's folders (predictions, a tracker's output, video.json): their layout and
#              the checked reads
#   scoring/   the array scorer behind `run-benchmark score`, per-method scoring, the intervals
#   runner/    the data as the benchmark reads it, the prediction cache, the runner with its
#              provenance, and the embedded default
# The leaderboard files are written by ft::reports.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video)  # the dis-flow tracker
ft_add_library(benchmarks
  SOURCES
    methods/forecast_method.cc
    methods/method_registry.cc
    methods/method_availability.cc
    methods/static_method.cc
    methods/nearest_neighbour.cc
    methods/oracle_resim.cc
    tracking/point_tracker.cc
    tracking/static_tracker.cc
    tracking/flow_tracker.cc
    tracking/tracker_registry.cc
    tracking/track_score.cc
    tracking/point_tracking.cc
    external/external_layout.cc
    external/external_files.cc
    external/video_mapping.cc
    external/external_predictions.cc
    external/external_tracker.cc
    scoring/score_arrays.cc
    scoring/method_scoring.cc
    scoring/split_statistics.cc
    runner/run_config.cc
    runner/eval_data.cc
    runner/prediction_cache.cc
    runner/run_plan.cc
    runner/run_versions.cc
    runner/benchmark_runner.cc
    runner/default_benchmark.cc
  PUBLIC_LIBS ft::core ft::metrics ft::scenes ft::dataset
  PRIVATE_LIBS ft::sim ft::engines ft::render ft::generator)
# the dis-flow tracker's OpenCV side, loaded on demand (tracking/flow_tracker.h)
ft_add_module(ft_flow_tracker SOURCES tracking/flow_tracker_library.cc
              LIBS ft::core opencv_core opencv_imgproc opencv_video)
add_dependencies(ft_benchmarks ft_flow_tracker)  # whatever runs the tracker finds it built

# compiled-in methods: the oracles follow the engines (core/config.h), the learned methods need
# LibTorch. Their registry entries (methods/track_model_method.cc) load the LibTorch side on demand from
# its own library, libft_torch_methods.so in <build or prefix>/<libdir>/futuretracks
# (methods/torch_methods.h), so the programs linking ft::benchmarks start without LibTorch.
if(FT_WITH_TORCH)
  ft_add_module(ft_torch_methods SOURCES methods/torch_methods_library.cc
                LIBS ft::model ft::dataset ft::core)
  target_sources(ft_benchmarks PRIVATE methods/track_model_method.cc)
  add_dependencies(ft_benchmarks ft_torch_methods)  # whatever runs the methods finds it built
endif()
