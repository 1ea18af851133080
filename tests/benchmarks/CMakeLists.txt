# Tests of ft::benchmarks: the array scorer behind `run-benchmark score`.
ft_add_test(benchmarks_score_arrays_test SOURCES score_arrays_test.cc LIBS ft::benchmarks)
# the forecaster registry, the methods that need no rendering, leaderboard helpers
ft_add_test(benchmarks_forecaster_registry_test SOURCES forecaster_registry_test.cc LIBS ft::benchmarks)
# the embedded default: eval-id + eval-ood + train data, both eval splits on the leaderboard
ft_add_test(benchmarks_default_benchmark_test SOURCES default_benchmark_test.cc
            LIBS ft::benchmarks ft::dataset ft::generator)
