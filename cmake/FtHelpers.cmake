# ft_add_library(name SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# One library target per folder, with an ft:: alias; headers are included as "folder/file.h".
function(ft_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(ft_${name} STATIC ${ARG_SOURCES})
  add_library(ft::${name} ALIAS ft_${name})
  target_include_directories(ft_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:include/futuretracks>)
  set_target_properties(ft_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(ft_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  target_compile_options(ft_${name} PRIVATE -Wall -Wextra -Wundef)
endfunction()

# ft_add_module(name SOURCES ... LIBS ...)
# A shared library loaded on demand (core/shared_library.h): lib<name>.so in
# <build>/<libdir>/futuretracks, installed into <prefix>/<libdir>/futuretracks. Only what its
# sources mark visibility("default") is exported; the static libraries linked in stay private.
include(GNUInstallDirs)
set(FT_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/futuretracks)
function(ft_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wundef)
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${FT_MODULE_DIR})
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  # every symbol resolved at link time, except in sanitizer and fuzz builds: there clang's
  # runtimes live in the executable that loads the library
  if(NOT FT_SANITIZE AND NOT FT_FUZZ)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION ${FT_MODULE_DIR})
endfunction()

# ft_add_test(name SOURCES ... LIBS ... [LABELS ...] [THREADED] [ONE_PROCESS])
# One line per test program: builds a gtest binary and registers its cases with CTest, each
# case a process of its own; with ONE_PROCESS the whole program is one CTest test (for
# programs of many millisecond cases whose start dominates, such as loading LibTorch).
function(ft_add_test name)
  cmake_parse_arguments(ARG "THREADED;ONE_PROCESS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES ${name}.cc)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  # A test file's compile time is mostly headers (GoogleTest's, the libraries') and the
  # optimiser: a program's files are compiled as one unit, and at -O1 (the test code drives
  # the libraries, built -O3, and checks their results; it runs as fast)
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  list(LENGTH ARG_SOURCES _n)
  if(_n GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS fast)
  endif()
  if(ARG_THREADED)
    # runs our own threads: built by the `threaded_tests` target and run under ThreadSanitizer
    # by `scripts/test.sh --sanitize thread`
    set_property(GLOBAL APPEND PROPERTY FT_THREADED_TESTS ${name})
  endif()
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# ft_add_subdirectories(a b c): adds each listed folder that has a CMakeLists.txt, so test and
# perf trees can mirror the source tree one folder at a time.
macro(ft_add_subdirectories)
  foreach(_ft_dir ${ARGN})
    if(_ft_dir STREQUAL "model" AND NOT FT_WITH_TORCH)
      continue()  # the forecaster folders (model/, tests/model, perf/model) need LibTorch
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_ft_dir}/CMakeLists.txt)
      add_subdirectory(${_ft_dir})
    endif()
  endforeach()
endmacro()

# ft_add_bench(name SOURCES ... LIBS ...): a Google Benchmark program in build/perf.
function(ft_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES ${name}.cc)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/perf)
endfunction()

# ft_find_numpy_python(VAR): the first of Python3_EXECUTABLE and /usr/bin/python3 that can
# import NumPy, else Python3_EXECUTABLE (the NumPy scripts then report themselves skipped), else
# empty. For the cross-checks registered under the `python` label.
function(ft_find_numpy_python var)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  set(_found "")
  foreach(_candidate ${Python3_EXECUTABLE} /usr/bin/python3)
    if(_candidate AND EXISTS ${_candidate} AND NOT _found)
      execute_process(COMMAND ${_candidate} -c "import numpy"
                      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(_found ${_candidate})
      endif()
    endif()
  endforeach()
  if(NOT _found AND Python3_EXECUTABLE)
    set(_found ${Python3_EXECUTABLE})
  endif()
  set(${var} "${_found}" PARENT_SCOPE)
endfunction()
