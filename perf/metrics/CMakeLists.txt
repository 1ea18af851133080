# Timings of the metric suite (paper-size split, FVMD of 3 x 20 futures); see metrics_bench.cc.
ft_add_bench(metrics_bench LIBS ft::metrics)
