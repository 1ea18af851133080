# Tests of ft::benchmarks: the array scorer behind `run-benchmark score`.
ft_add_test(benchmarks_score_arrays_test SOURCES scoring/score_arrays_test.cc LIBS ft::benchmarks THREADED)
# the method registry: names, specs, roles, ranks and the hooks of each resolved method
ft_add_test(benchmarks_method_registry_test SOURCES methods/method_registry_test.cc LIBS ft::benchmarks THREADED)
# the forecasting-method interface's contract, and the built-in methods that need no rendering
ft_add_test(benchmarks_forecast_method_test SOURCES methods/forecast_method_test.cc
            LIBS ft::benchmarks)
ft_add_test(benchmarks_static_method_test SOURCES methods/static_method_test.cc
            LIBS ft::benchmarks)
ft_add_test(benchmarks_nearest_neighbour_test SOURCES methods/nearest_neighbour_test.cc
            LIBS ft::benchmarks THREADED)
ft_add_test(benchmarks_oracle_resim_test SOURCES methods/oracle_resim_test.cc
            LIBS ft::benchmarks)
# the prediction cache: key bytes, hits, files
ft_add_test(benchmarks_prediction_cache_test SOURCES runner/prediction_cache_test.cc LIBS ft::benchmarks THREADED)
# the embedded default: eval-id + eval-ood + train data, both eval splits on the leaderboard
ft_add_test(benchmarks_default_benchmark_test SOURCES runner/default_benchmark_test.cc
            LIBS ft::benchmarks ft::reports ft::dataset ft::generator THREADED)
# video.json: positions between a video of another size and the data's frame, both ways
ft_add_test(benchmarks_video_mapping_test SOURCES external/video_mapping_test.cc LIBS ft::benchmarks THREADED)
# the checked reads of a user's folder of .npy files against FIFOs, devices, symlink loops and
# files that change between the check and the read
ft_add_test(benchmarks_external_files_test SOURCES external/external_files_test.cc LIBS ft::benchmarks)
# per-scene bootstrap intervals and the paired comparisons with the best method
ft_add_test(benchmarks_split_statistics_test SOURCES scoring/split_statistics_test.cc LIBS ft::benchmarks)
# the LibTorch methods resolved from a --checkpoints folder: tiny checkpoints trained with
# train-forecaster on a split made with generate-dataset, 1 and 2 conditioning frames
if(FT_WITH_TORCH AND TARGET train-forecaster)
  ft_add_test(benchmarks_track_model_method_test SOURCES methods/track_model_method_test.cc
              LIBS ft::benchmarks ft::model)
  add_dependencies(benchmarks_track_model_method_test train-forecaster generate-dataset)
endif()
# which method runs on which split: what it reads against what the split kept
ft_add_test(benchmarks_method_availability_test SOURCES methods/method_availability_test.cc
            LIBS ft::benchmarks)
# the runner's plan: refused flags, the splits and methods of a run, each scene's input,
# which method runs where, and the cached, own-shard and other-shard predictions
ft_add_test(benchmarks_run_plan_test SOURCES runner/run_plan_test.cc LIBS ft::benchmarks)
# the layouts of a user's folders, and the two external methods on their own: reads, writes,
# refusals, the mapping from a tracker's video, cache key and input checks
ft_add_test(benchmarks_external_layout_test SOURCES external/external_layout_test.cc
            LIBS ft::benchmarks)
ft_add_test(benchmarks_external_predictions_test SOURCES external/external_predictions_test.cc
            LIBS ft::benchmarks)
ft_add_test(benchmarks_external_tracker_test SOURCES external/external_tracker_test.cc
            LIBS ft::benchmarks)
# the static tracker: the query grid at every frame, all visible, without frames
ft_add_test(benchmarks_static_tracker_test SOURCES tracking/static_tracker_test.cc
            LIBS ft::benchmarks)
# the built-in trackers by name, --trackers refusals, the external trackers of the methods
ft_add_test(benchmarks_tracker_registry_test SOURCES tracking/tracker_registry_test.cc
            LIBS ft::benchmarks)
# PointTracker::Track's checks of a tracker's input and output
ft_add_test(benchmarks_point_tracker_test SOURCES tracking/point_tracker_test.cc
            LIBS ft::benchmarks)
# the TAP-Vid scoring of tracks: hand-worked cases, --size scaling, the report and its refusals
ft_add_test(benchmarks_track_score_test SOURCES tracking/track_score_test.cc LIBS ft::benchmarks)
# the point-tracking table on a hand-written split: the rows over all and moving points
ft_add_test(benchmarks_point_tracking_test SOURCES tracking/point_tracking_test.cc
            LIBS ft::benchmarks THREADED)
# the dis-flow tracker on synthetic videos: a translated texture, a point leaving the image,
# a background point covered by a moving square
ft_add_test(benchmarks_flow_tracker_test SOURCES tracking/flow_tracker_test.cc LIBS ft::benchmarks)
