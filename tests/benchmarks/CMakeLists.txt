# Tests of ft::benchmarks: the array scorer behind `run-benchmark score`.
ft_add_test(benchmarks_score_arrays_test SOURCES score_arrays_test.cc LIBS ft::benchmarks)
