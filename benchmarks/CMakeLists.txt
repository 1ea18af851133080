# ft::benchmarks: evaluation glue between the data and the metrics. For now the array
# scorer behind `run-benchmark score` (score_arrays.*); the forecaster runner joins it later.
ft_add_library(benchmarks
  SOURCES score_arrays.cc
  PUBLIC_LIBS ft::core ft::metrics)
