# Fuzz harnesses of the readers of outside input (one file per reader, FT_FUZZ_TARGET in
# fuzz_target.h). The normal build runs their seed corpora and saved crash inputs through the
# same entry functions (fuzz_regression_test); the FT_FUZZ=ON build (clang, cmake/FtFuzz.cmake)
# also makes one libFuzzer program per harness, <name>_fuzz, each run by CTest for a bounded
# time under the label `fuzz`.
add_library(ft_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(ft_fuzz_support PUBLIC ft::core)
target_include_directories(ft_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})

# the two checks of ft::benchmarks the harnesses call, without the rest of that library (its
# simulation, rendering and OpenCV dependencies)
add_library(ft_fuzz_external_files STATIC ${PROJECT_SOURCE_DIR}/benchmarks/external/external_files.cc)
target_link_libraries(ft_fuzz_external_files PUBLIC ft::core)
add_library(ft_fuzz_score_arrays STATIC ${PROJECT_SOURCE_DIR}/benchmarks/scoring/score_arrays.cc)
target_link_libraries(ft_fuzz_score_arrays PUBLIC ft::core ft::metrics)

# harness name and the libraries its reader lives in
set(_ft_fuzz_libs_npy ft::core)
set(_ft_fuzz_libs_png ft::core)
set(_ft_fuzz_libs_config_json ft::scenes)
set(_ft_fuzz_libs_scene_json ft::scenes)
set(_ft_fuzz_libs_manifest ft::dataset)
set(_ft_fuzz_libs_mesh ft::scenes)
set(_ft_fuzz_libs_external_folder ft_fuzz_external_files)
set(_ft_fuzz_libs_score_arrays ft_fuzz_score_arrays)
set(_ft_fuzz_harnesses npy png config_json scene_json manifest mesh external_folder score_arrays)

set(_ft_fuzz_sources)
set(_ft_fuzz_all_libs)
foreach(_h ${_ft_fuzz_harnesses})
  list(APPEND _ft_fuzz_sources ${_h}_fuzz.cc)
  list(APPEND _ft_fuzz_all_libs ${_ft_fuzz_libs_${_h}})
endforeach()
list(REMOVE_DUPLICATES _ft_fuzz_all_libs)
ft_add_test(fuzz_regression_test SOURCES fuzz_regression_test.cc ${_ft_fuzz_sources}
            LIBS ft_fuzz_support ${_ft_fuzz_all_libs})

if(FT_FUZZ)
  foreach(_h ${_ft_fuzz_harnesses})
    ft_add_fuzzer(${_h} ${_h}_fuzz.cc ft_fuzz_support ${_ft_fuzz_libs_${_h}})
  endforeach()
endif()
