cmake_minimum_required(VERSION 3.22)
project(futuretracks VERSION 0.1.0 LANGUAGES C CXX)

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

enable_testing()

# libraries in data-flow order: scenes -> sim -> render -> dataset (format) -> generator;
# benchmarks -> metrics -> reports
ft_add_subdirectories(core scenes sim render metrics dataset model generator benchmarks reports tools)
if(FT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FT_BUILD_BENCH)
  add_subdirectory(perf)
endif()
