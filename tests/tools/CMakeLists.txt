# Tests of the command-line tools, run as real processes.
ft_add_test(generate_dataset_cli_test LIBS ft::core)
add_dependencies(generate_dataset_cli_test generate-dataset)

# run-benchmark score: bad inputs and the report, through the built binary
if(TARGET run-benchmark)
  ft_add_test(run_benchmark_score_test LIBS ft::core ft::metrics)
  add_dependencies(run_benchmark_score_test run-benchmark)
endif()
