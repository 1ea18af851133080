# Tests of ft::reports: the leaderboard writers (their end-to-end output is checked through
# run-benchmark in tests/tools/run_benchmark_e2e_test.cc and run_benchmark_browser_test.cc).
ft_add_test(reports_leaderboard_test SOURCES leaderboard_test.cc LIBS ft::reports)
ft_add_test(reports_metric_chart_test SOURCES metric_chart_test.cc LIBS ft::reports)
