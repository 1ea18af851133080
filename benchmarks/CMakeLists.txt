# ft::benchmarks: evaluation glue between the data and the metrics: the array scorer behind
# `run-benchmark score` (score_arrays.*), the forecaster interface and its closed registry
# (forecaster*.{h,cc} and one file per method, each with its registry entry), the data as the
# benchmark reads it (eval_data.*), the prediction cache, the runner with its scoring and
# provenance, and the embedded default. The leaderboard files are written by ft::reports.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video)  # the dis-flow tracker
ft_add_library(benchmarks
  SOURCES
    score_arrays.cc
    track_score.cc
    forecaster.cc
    eval_data.cc
    prediction_cache.cc
    static_forecaster.cc
    nearest_neighbour.cc
    oracle_resim.cc
    external_files.cc
    video_mapping.cc
    external_predictions.cc
    external_tracker.cc
    point_tracker.cc
    static_tracker.cc
    flow_tracker.cc
    tracker_registry.cc
    point_tracking.cc
    forecaster_registry.cc
    method_availability.cc
    method_scoring.cc
    split_statistics.cc
    run_versions.cc
    benchmark_runner.cc
    default_benchmark.cc
  PUBLIC_LIBS ft::core ft::metrics ft::scenes ft::dataset
  PRIVATE_LIBS ft::sim ft::engines ft::render ft::generator)
# the dis-flow tracker's OpenCV side, loaded on demand (flow_tracker.h)
ft_add_module(ft_flow_tracker SOURCES flow_tracker_library.cc
              LIBS ft::core opencv_core opencv_imgproc opencv_video)
add_dependencies(ft_benchmarks ft_flow_tracker)  # whatever runs the tracker finds it built

# compiled-in methods: the oracles follow the engines (core/config.h), the learned methods need
# LibTorch. Their registry entries (model_forecaster.cc) load the LibTorch side on demand from
# its own library, libft_torch_methods.so in <build or prefix>/<libdir>/futuretracks
# (torch_methods.h), so the programs linking ft::benchmarks start without LibTorch.
if(FT_WITH_TORCH)
  ft_add_module(ft_torch_methods SOURCES torch_methods_library.cc
                LIBS ft::model ft::dataset ft::core)
  target_sources(ft_benchmarks PRIVATE model_forecaster.cc)
  add_dependencies(ft_benchmarks ft_torch_methods)  # whatever runs the methods finds it built
endif()
