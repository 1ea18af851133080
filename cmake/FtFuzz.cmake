# FT_FUZZ=ON: the libFuzzer build (clang only). Every target is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (undefined behaviour aborts), and tests/fuzz adds
# one fuzzer program per harness, linked with -fsanitize=fuzzer, that CTest runs for
# FT_FUZZ_SECONDS over its seed corpus under the label `fuzz`, with the limits every input must
# keep: 256 MB of memory (-rss_limit_mb, -malloc_limit_mb) and 1 s (-timeout).
option(FT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
set(FT_FUZZ_SECONDS 20 CACHE STRING "Seconds CTest runs each fuzz harness (label fuzz)")

if(FT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "futuretracks: FT_FUZZ=ON needs clang (libFuzzer), but the compilers are "
                        "${CMAKE_C_COMPILER_ID} and ${CMAKE_CXX_COMPILER_ID}; configure with "
                        "CC=clang CXX=clang++ (Debian: clang) in a build folder of its own")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "futuretracks: libFuzzer harnesses with ASan and UBSan (FT_FUZZ=ON)")
endif()

# ft_add_fuzzer(NAME SOURCE LIBS...): the program fuzz/NAME_fuzz from SOURCE (an
# FT_FUZZ_TARGET), linked with LIBS, and its bounded CTest run fuzz_NAME (new inputs go to a corpus in the build
# folder, crash inputs to fuzz/artifacts/NAME/; the seed corpus in the source tree is only read).
function(ft_add_fuzzer name source)
  add_executable(${name}_fuzz ${source})
  target_compile_definitions(${name}_fuzz PRIVATE FT_FUZZ_LIBFUZZER)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz_${name}
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzzer.sh $<TARGET_FILE:${name}_fuzz>
                   ${CMAKE_BINARY_DIR}/fuzz/corpus/${name} ${CMAKE_BINARY_DIR}/fuzz/artifacts/${name}
                   ${FT_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${name}
                   ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/${name})
  # one at a time: the 1 s limit is wall-clock time, which harnesses sharing cores would lose
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 600 RUN_SERIAL TRUE)
endfunction()
