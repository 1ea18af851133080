# Tests of ft::benchmarks: the array scorer behind `run-benchmark score`.
ft_add_test(benchmarks_score_arrays_test SOURCES score_arrays_test.cc LIBS ft::benchmarks THREADED)
# the forecaster registry, the methods that need no rendering and the hooks of each method
ft_add_test(benchmarks_forecaster_registry_test SOURCES forecaster_registry_test.cc LIBS ft::benchmarks THREADED)
# the prediction cache: key bytes, hits, files
ft_add_test(benchmarks_prediction_cache_test SOURCES prediction_cache_test.cc LIBS ft::benchmarks THREADED)
# the embedded default: eval-id + eval-ood + train data, both eval splits on the leaderboard
ft_add_test(benchmarks_default_benchmark_test SOURCES default_benchmark_test.cc
            LIBS ft::benchmarks ft::reports ft::dataset ft::generator THREADED)
# video.json: positions between a video of another size and the data's frame, both ways
ft_add_test(benchmarks_video_mapping_test SOURCES video_mapping_test.cc LIBS ft::benchmarks THREADED)
# the checked reads of a user's folder of .npy files against FIFOs, devices, symlink loops and
# files that change between the check and the read
ft_add_test(benchmarks_external_files_test SOURCES external_files_test.cc LIBS ft::benchmarks)
# per-scene bootstrap intervals and the paired comparisons with the best method
ft_add_test(benchmarks_split_statistics_test SOURCES split_statistics_test.cc LIBS ft::benchmarks)
# the LibTorch methods resolved from a --checkpoints folder: tiny checkpoints trained with
# train-forecaster on a split made with generate-dataset, 1 and 2 conditioning frames
if(FT_WITH_TORCH AND TARGET train-forecaster)
  ft_add_test(benchmarks_model_forecaster_test SOURCES model_forecaster_test.cc
              LIBS ft::benchmarks ft::model)
  add_dependencies(benchmarks_model_forecaster_test train-forecaster generate-dataset)
endif()
# which method runs on which split: what it reads against what the split kept
ft_add_test(benchmarks_method_availability_test SOURCES method_availability_test.cc
            LIBS ft::benchmarks)
