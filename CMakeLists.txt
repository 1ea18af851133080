cmake_minimum_required(VERSION 3.22)
project(futuretracks VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(FtOptions)
include(FtHelpers)
include(FtFuzz)      # FT_FUZZ=ON (clang): libFuzzer harnesses
include(FtSanitize)  # FT_SANITIZE=address,undefined or thread

# core/config.h: the backends compiled into this build (one header, 1 or 0 each)
configure_file(cmake/config.h.in ${CMAKE_BINARY_DIR}/generated/core/config.h @ONLY)

# the files the programs ship with, where they look for them: <bin>/../share/futuretracks
# (core/data_dir.h). Links into the source tree here; copies when installed.
set(FT_SHARE_DIR ${CMAKE_BINARY_DIR}/share/futuretracks)
file(MAKE_DIRECTORY ${FT_SHARE_DIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/model/checkpoints ${FT_SHARE_DIR}/checkpoints SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/model/recipe.json ${FT_SHARE_DIR}/recipe.json SYMBOLIC)

enable_testing()

# libraries in data-flow order: scenes -> sim -> render -> dataset (the format) -> generator ->
# viewer, preview; dataset -> benchmarks -> metrics -> reports; tools/ holds the thin mains
ft_add_subdirectories(core scenes sim render metrics dataset model generator viewer preview
                      benchmarks reports tools)
if(FT_WITH_PYTHON)
  add_subdirectory(python)  # the Python package futuretracks (docs/python.md)
endif()
if(FT_BUILD_TESTS)
  add_subdirectory(tests)
  # the test programs declared THREADED (ft_add_test), for the ThreadSanitizer pass: built by
  # the target threaded_tests, their paths listed one per line in threaded_tests.txt
  get_property(_ft_threaded_tests GLOBAL PROPERTY FT_THREADED_TESTS)
  add_custom_target(threaded_tests)
  if(_ft_threaded_tests)
    add_dependencies(threaded_tests ${_ft_threaded_tests})
  endif()
  list(TRANSFORM _ft_threaded_tests REPLACE "(.+)" "$<TARGET_FILE:\\1>")
  list(JOIN _ft_threaded_tests "\n" _ft_threaded_paths)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/threaded_tests.txt CONTENT "${_ft_threaded_paths}\n")
endif()
if(FT_BUILD_PERF)
  add_subdirectory(perf)
endif()

include(FtInstall)
