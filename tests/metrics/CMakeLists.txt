# Unit tests of ft::metrics, one file per metrics/<file>.cc, plus the NumPy cross-check.
foreach(_test track_set frechet_distance fvmd_features fvmd pairwise_mse best_of_k
              mse_min mse_mean mse_meant kappa lrtl metric_suite point_tracks occlusion_accuracy
              points_within jaccard tapvid_metrics energy_distance bootstrap clip_window
              metric_columns)
  ft_add_test(metrics_${_test}_test SOURCES ${_test}_test.cc LIBS ft::metrics THREADED)
endforeach()

# Independent NumPy re-implementation compared with `run-benchmark score` (label: python).
# Prefers an interpreter that has NumPy; the script exits 77 (skipped) when none has it.
ft_find_numpy_python(_ft_python)
if(_ft_python)
  add_test(NAME metrics_crosscheck_numpy
           COMMAND ${_ft_python} ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_metrics.py
                   --run-benchmark $<TARGET_FILE:run-benchmark>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/crosscheck)
  set_tests_properties(metrics_crosscheck_numpy PROPERTIES
                       LABELS python SKIP_RETURN_CODE 77 TIMEOUT 1200)
  # the TAP-Vid point-tracking metrics against `run-benchmark track-score`
  add_test(NAME metrics_crosscheck_tapvid
           COMMAND ${_ft_python} ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_tapvid.py
                   --run-benchmark $<TARGET_FILE:run-benchmark>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/crosscheck_tapvid)
  set_tests_properties(metrics_crosscheck_tapvid PROPERTIES
                       LABELS python SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "metrics: no python3 found, the NumPy cross-check is not registered")
endif()
