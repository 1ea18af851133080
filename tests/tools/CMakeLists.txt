# Tests of the command-line tools, run as real processes.
ft_add_test(generate_dataset_cli_test LIBS ft::core)
add_dependencies(generate_dataset_cli_test generate-dataset)

# run-benchmark score: bad inputs and the report, through the built binary
if(TARGET run-benchmark)
  ft_add_test(run_benchmark_score_test LIBS ft::core ft::metrics)
  add_dependencies(run_benchmark_score_test run-benchmark)
  ft_add_test(run_benchmark_track_score_test LIBS ft::core)
  add_dependencies(run_benchmark_track_score_test run-benchmark)
endif()

# run-benchmark end to end: a tiny generated dataset, every method, the leaderboard files,
# bad external predictions; and the HTML report rendered in headless Chromium
if(TARGET run-benchmark)
  ft_add_test(run_benchmark_e2e_test LIBS ft::core)
  add_dependencies(run_benchmark_e2e_test run-benchmark generate-dataset)
  ft_add_test(run_benchmark_tracking_test LIBS ft::core ft::benchmarks)
  add_dependencies(run_benchmark_tracking_test run-benchmark generate-dataset)
  ft_add_test(run_benchmark_browser_test LIBS ft::core LABELS browser)
  add_dependencies(run_benchmark_browser_test run-benchmark generate-dataset)
endif()

# generate-dataset killed at 20 moments and rerun: byte-identical results (resume)
ft_add_test(generate_dataset_resume_test LIBS ft::core LABELS slow)
add_dependencies(generate_dataset_resume_test generate-dataset)

# run-benchmark --shard i/N into one cache, then the final scoring run
ft_add_test(run_benchmark_shard_test LIBS ft::core)
add_dependencies(run_benchmark_shard_test run-benchmark generate-dataset)
