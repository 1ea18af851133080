# Tests of the command-line tools, run as real processes.
ft_add_test(generate_dataset_cli_test LIBS ft::core)
add_dependencies(generate_dataset_cli_test generate-dataset)

# run-benchmark score: bad inputs and the report, through the built binary
ft_add_test(run_benchmark_score_test LIBS ft::core ft::metrics)
add_dependencies(run_benchmark_score_test run-benchmark)
ft_add_test(run_benchmark_track_score_test LIBS ft::core)
add_dependencies(run_benchmark_track_score_test run-benchmark)

# run-benchmark end to end: a tiny generated dataset, every method, the leaderboard files,
# bad external predictions; and the HTML report rendered in headless Chromium
ft_add_test(run_benchmark_e2e_test LIBS ft::core)
add_dependencies(run_benchmark_e2e_test run-benchmark generate-dataset)
ft_add_test(run_benchmark_tracking_test LIBS ft::core ft::benchmarks)
add_dependencies(run_benchmark_tracking_test run-benchmark generate-dataset)
ft_add_test(run_benchmark_browser_test LIBS ft::core LABELS browser)
add_dependencies(run_benchmark_browser_test run-benchmark generate-dataset)

# generate-dataset view: the page driven in headless Chromium (slider, futures, layers), the drawn
# tracks against tracks.npy, and a 1,000-scene split that loads only the scene shown
ft_add_test(generate_dataset_view_browser_test LIBS ft::core ft::metrics LABELS browser)
add_dependencies(generate_dataset_view_browser_test generate-dataset)

# train-forecaster killed (SIGKILL) or stopped (SIGTERM) and rerun: the same weights
if(TARGET train-forecaster)
  ft_add_test(train_forecaster_resume_test LIBS ft::model ft::dataset ft::core ${TORCH_LIBRARIES}
              LABELS slow)
  add_dependencies(train_forecaster_resume_test train-forecaster)
endif()

# a learned method trained on other data than the split's: its rows marked in every file
if(FT_WITH_TORCH)
  ft_add_test(run_benchmark_provenance_test LIBS ft::core)
  add_dependencies(run_benchmark_provenance_test run-benchmark generate-dataset)
endif()

# forecaster-2f: a tiny 2-frame checkpoint scored where the split kept frame 1, listed as not
# run where it did not, the other rows unchanged
if(TARGET run-benchmark AND TARGET train-forecaster)
  ft_add_test(run_benchmark_two_frames_test LIBS ft::model ft::dataset ft::core ${TORCH_LIBRARIES})
  add_dependencies(run_benchmark_two_frames_test run-benchmark generate-dataset train-forecaster)
endif()

# generate-dataset killed at 20 moments and rerun: byte-identical results (resume)
ft_add_test(generate_dataset_resume_test LIBS ft::core LABELS slow)
add_dependencies(generate_dataset_resume_test generate-dataset)

# run-benchmark --shard i/N into one cache, then the final scoring run
ft_add_test(run_benchmark_shard_test LIBS ft::core)
add_dependencies(run_benchmark_shard_test run-benchmark generate-dataset)

# run-benchmark killed while it makes predictions and rerun: finished ones are reused
ft_add_test(run_benchmark_resume_test LIBS ft::core LABELS slow)
add_dependencies(run_benchmark_resume_test run-benchmark generate-dataset)

# a real full (tmpfs), read-only or wrong output location: exit 2 with the reason, reruns
# identical once the fault is gone (needs root to mount; skipped otherwise)
add_test(NAME disk_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_faults_test.sh
                                  ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(disk_faults PROPERTIES LABELS "fast" SKIP_RETURN_CODE 77 TIMEOUT 300)

# hostile files (npy, JSON, meshes, FIFOs, devices, symlink loops) given to the real tools:
# exit 2 within a second, naming the file
ft_add_test(hostile_files_test LIBS ft::core)
add_dependencies(hostile_files_test run-benchmark generate-dataset)

# what the tools load at start-up, and the libraries they load on demand
add_test(NAME tools_startup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/startup_test.sh
                                    ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(tools_startup PROPERTIES LABELS "fast" TIMEOUT 300)

# one writer per part: a held folder or shard refuses generate-dataset, merge, run-benchmark
# and train-forecaster before they write; another shard runs beside it
ft_add_test(one_writer_test LIBS ft::core)
add_dependencies(one_writer_test generate-dataset run-benchmark)
if(TARGET train-forecaster)
  add_dependencies(one_writer_test train-forecaster)
  target_compile_definitions(one_writer_test PRIVATE FT_TEST_TRAIN_FORECASTER=1)
else()
  target_compile_definitions(one_writer_test PRIVATE FT_TEST_TRAIN_FORECASTER=0)
endif()

# two generate-dataset writers of one root (or one shard) started at random offsets, 20 trials:
# one writes, the other is refused before it writes, and the dataset equals a single run's
ft_add_test(two_writers_test LIBS ft::core LABELS slow)
add_dependencies(two_writers_test generate-dataset)

# generate-dataset stopped by SIGTERM or SIGINT mid-run: 128 + n, nothing in flight left, and
# the same command resumes to an uninterrupted run's bytes
ft_add_test(stop_signals_test LIBS ft::core LABELS slow)
add_dependencies(stop_signals_test generate-dataset)

# readers while another process extends the dataset: every manifest read is a state the writer
# left, every scene it lists complete; verify runs meanwhile find nothing
ft_add_test(readers_test LIBS ft::dataset LABELS slow)
add_dependencies(readers_test generate-dataset)
