# Tests of ft::benchmarks, one program per folder (a file per source inside it, as the tree):
# methods/: the registry (names, specs, roles, ranks, the hooks of each resolved method), the
# contract ForecastMethod::Predict checks, the methods that need no rendering, and which method
# runs on which split
ft_add_test(benchmarks_methods_test
            SOURCES methods/method_registry_test.cc methods/forecast_method_test.cc
                    methods/static_method_test.cc methods/nearest_neighbour_test.cc
                    methods/oracle_resim_test.cc methods/method_availability_test.cc
            LIBS ft::benchmarks THREADED)
# tracking/: the static tracker, the tracker registry and --trackers, PointTracker::Track's
# checks, the TAP-Vid scoring of tracks (hand-worked cases, --size), the point-tracking table
# on a hand-written split, and the dis-flow tracker on synthetic videos
ft_add_test(benchmarks_tracking_test
            SOURCES tracking/static_tracker_test.cc tracking/tracker_registry_test.cc
                    tracking/point_tracker_test.cc tracking/track_score_test.cc
                    tracking/point_tracking_test.cc tracking/flow_tracker_test.cc
            LIBS ft::benchmarks THREADED)
# external/: the layouts of a user's folders; the checked reads against FIFOs, devices,
# symlink loops and files that change between the check and the read; video.json's mapping
# both ways; the two external methods on their own (reads, writes, refusals, cache key)
ft_add_test(benchmarks_external_test
            SOURCES external/external_layout_test.cc external/external_files_test.cc
                    external/video_mapping_test.cc external/external_predictions_test.cc
                    external/external_tracker_test.cc
            LIBS ft::benchmarks THREADED)
# scoring/: the array scorer behind `run-benchmark score`; per-scene bootstrap intervals and
# the paired comparisons with the best method
ft_add_test(benchmarks_scoring_test
            SOURCES scoring/score_arrays_test.cc scoring/split_statistics_test.cc
            LIBS ft::benchmarks THREADED)
# runner/: the run's plan (refused flags, splits, methods, each scene's input, what runs where,
# the cached, own-shard and other-shard predictions) and the prediction cache (key bytes, hits,
# files)
ft_add_test(benchmarks_runner_test SOURCES runner/run_plan_test.cc runner/prediction_cache_test.cc
            LIBS ft::benchmarks THREADED)
# the embedded default: eval-id + eval-ood + train data, both eval splits on the leaderboard
ft_add_test(benchmarks_default_benchmark_test SOURCES runner/default_benchmark_test.cc
            LIBS ft::benchmarks ft::reports ft::dataset ft::generator THREADED)
# the LibTorch methods resolved from a --checkpoints folder: tiny checkpoints trained with
# train-forecaster on a split made with generate-dataset, 1 and 2 conditioning frames
if(FT_WITH_TORCH AND TARGET train-forecaster)
  ft_add_test(benchmarks_track_model_method_test SOURCES methods/track_model_method_test.cc
              LIBS ft::benchmarks ft::model)
  add_dependencies(benchmarks_track_model_method_test train-forecaster generate-dataset)
endif()
