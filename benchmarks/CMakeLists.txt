# ft::benchmarks: evaluation glue between the data and the metrics: the array scorer behind
# `run-benchmark score` (score_arrays.*), the forecaster interface and its closed registry
# (forecaster*.{h,cc} and one file per method), the runner, the embedded default and the
# leaderboard writers.
ft_add_library(benchmarks
  SOURCES
    score_arrays.cc
    forecaster.cc
    eval_data.cc
    static_forecaster.cc
    nearest_neighbour.cc
    oracle_resim.cc
    external_predictions.cc
    forecaster_registry.cc
    benchmark_runner.cc
    leaderboard.cc
    leaderboard_html.cc
    default_benchmark.cc
  PUBLIC_LIBS ft::core ft::metrics ft::scenes
  PRIVATE_LIBS ft::sim ft::engines ft::render ft::dataset ft::generator)

# compiled-in methods: the oracles follow the engines, the learned methods need LibTorch
if(FT_WITH_BULLET)
  target_compile_definitions(ft_benchmarks PRIVATE FT_WITH_BULLET=1)
endif()
if(FT_WITH_ODE)
  target_compile_definitions(ft_benchmarks PRIVATE FT_WITH_ODE=1)
endif()
if(TARGET ft_model)
  target_sources(ft_benchmarks PRIVATE model_forecaster.cc)
  target_link_libraries(ft_benchmarks PRIVATE ft::model)
  target_compile_definitions(ft_benchmarks PRIVATE FT_WITH_TORCH=1)
endif()
