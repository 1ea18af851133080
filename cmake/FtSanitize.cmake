# FT_SANITIZE: compiles and links the project's own code (libraries, tools, tests) with the
# compiler's sanitizers, e.g. -DFT_SANITIZE=address,undefined or -DFT_SANITIZE=thread.
# Empty (the default): a normal build. The Debian libraries (LibTorch, OpenCV, Mesa, assimp,
# Bullet, ODE, GoogleTest) stay uninstrumented; the sanitizer runtimes intercept their
# allocations and threads, and tests/sanitizers/*.supp hides what is theirs.
#
# Such a build is -O1 with frame pointers and line tables (-gline-tables-only: each frame of a
# report has its function, file and line, inlined frames included; with full debug
# information the build-asan folder of scripts/test.sh takes 2.3 GB instead of 0.85 GB;
# FT_SANITIZE_DEBUG=-g for a debugger's variables), and undefined behaviour aborts (so a test
# that hits it fails). CTest runs every test, and the test discovery, with ASAN_OPTIONS,
# UBSAN_OPTIONS, LSAN_OPTIONS and TSAN_OPTIONS naming those suppression files
# (ft_sanitizer_env.cmake in the build folder; scripts/test.sh --sanitize drives it all).
set(FT_SANITIZE "" CACHE STRING "Sanitizers for the project's code: address,undefined or thread (empty: none)")

if(FT_SANITIZE)
  string(REPLACE "," ";" _ft_san_list "${FT_SANITIZE}")
  foreach(_s ${_ft_san_list})
    if(NOT _s MATCHES "^(address|undefined|leak|thread)$")
      message(FATAL_ERROR "futuretracks: FT_SANITIZE names '${_s}'; expected a comma-separated "
                          "list of address, undefined, leak, thread")
    endif()
  endforeach()
  if("thread" IN_LIST _ft_san_list AND ("address" IN_LIST _ft_san_list OR "leak" IN_LIST _ft_san_list))
    message(FATAL_ERROR "futuretracks: FT_SANITIZE=${FT_SANITIZE}: thread cannot be combined "
                        "with address or leak; build them in two folders")
  endif()
  string(REPLACE ";" "," _ft_san_csv "${_ft_san_list}")
  set(FT_SANITIZE_DEBUG "-gline-tables-only" CACHE STRING
      "Debug information of a sanitizer build: -gline-tables-only (file:line in reports) or -g")
  set(_ft_san_flags -fsanitize=${_ft_san_csv} -fno-omit-frame-pointer -O1 ${FT_SANITIZE_DEBUG})
  if("undefined" IN_LIST _ft_san_list)
    list(APPEND _ft_san_flags -fno-sanitize-recover=undefined)
  endif()
  # after the build type's flags (-O3 -DNDEBUG for Release), so -O1 is the one that counts
  add_compile_options(${_ft_san_flags})
  add_link_options(-fsanitize=${_ft_san_csv})
  message(STATUS "futuretracks: sanitizers: ${_ft_san_csv}")

  # The runtime options every test runs with. halt_on_error/abort_on_error make a finding fail
  # the test; exitcode 66 (not 1 or 2) so a tool's own exit codes never hide one.
  # intercept_tls_get_addr=0: clang 14's runtime guesses the extent of each dynamic TLS block
  # from a header glibc stopped writing in 2.25 (glibc 2.25 and later malloc the blocks). When
  # a block's address happens to end in 0x010 it reads ASan's own chunk header as that header,
  # records a block at a nonsense address, and the leak check's thread tracer then crashes on
  # it ("Tracer caught signal 11") at the exit of a test that passed; the many libraries the
  # renderer loads make such blocks common. Without the interception the blocks are still
  # scanned: each is a malloc'd chunk reachable from its thread's DTV.
  set(_ft_supp ${PROJECT_SOURCE_DIR}/tests/sanitizers)
  set(_ft_san_env
      "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:exitcode=66:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:intercept_tls_get_addr=0:suppressions=${_ft_supp}/asan.supp"
      "LSAN_OPTIONS=exitcode=66:suppressions=${_ft_supp}/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=66:suppressions=${_ft_supp}/ubsan.supp"
      "TSAN_OPTIONS=halt_on_error=1:exitcode=66:second_deadlock_stack=1:suppressions=${_ft_supp}/tsan.supp")
  set(_ft_env_file ${CMAKE_BINARY_DIR}/ft_sanitizer_env.cmake)
  set(_ft_env_text "# written by cmake/FtSanitize.cmake: the sanitizer options of every test\n")
  foreach(_kv ${_ft_san_env})
    string(REGEX MATCH "^[A-Z_]+" _k "${_kv}")
    string(LENGTH "${_k}=" _klen)
    string(SUBSTRING "${_kv}" ${_klen} -1 _v)
    string(APPEND _ft_env_text "if(NOT DEFINED ENV{${_k}})\n  set(ENV{${_k}} \"${_v}\")\nendif()\n")
  endforeach()
  file(WRITE ${_ft_env_file} "${_ft_env_text}")
  # CTest reads this before any test folder: the tests and their discovery inherit it
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES ${_ft_env_file})
  # list each gtest binary's cases when CTest runs (under the options above), not at build time
  set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
endif()
