#!/usr/bin/env bash
# Sets up (installs packages, builds), runs the whole CTest suite, then checks the formatting
# of every C++ file (scripts/check_format.sh).
#   FT_TEST_LABELS   a CTest label regex to restrict the run (default: everything)
#   FT_CMAKE_ARGS    extra configure arguments (scripts/setup.sh), e.g. -DFT_WITH_TORCH=OFF
#
# scripts/test.sh --sanitize address,undefined
#   builds build-asan (clang, cmake/FtSanitize.cmake: our code instrumented, -O1 with line
#   tables, no perf/ programs, no Python module) and runs the fast tests under
#   AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer; any finding fails its test.
# scripts/test.sh --sanitize thread
#   builds build-tsan and runs the threaded parts under ThreadSanitizer: the fast test cases of
#   the programs declared THREADED in tests/ (the parallel loop, the generator, the benchmark
#   runner and methods, the metrics, the trainer; CMake target `threaded_tests`, listed in
#   build-tsan/threaded_tests.txt).
# The suppression files are tests/sanitizers/*.supp (third-party libraries only).
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize=${2:?--sanitize needs address,undefined or thread}; shift 2 ;;
    --sanitize=*) sanitize=${1#--sanitize=}; shift ;;
    *) echo "test.sh: unknown argument '$1' (expected --sanitize address,undefined|thread)" >&2
       exit 2 ;;
  esac
done

if [ -z "$sanitize" ]; then
  scripts/setup.sh
  BUILD_DIR=${FT_BUILD_DIR:-build}
  args=(--test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)")
  if [ -n "${FT_TEST_LABELS:-}" ]; then args+=(-L "$FT_TEST_LABELS"); fi
  status=0
  ctest "${args[@]}" || status=$?
  scripts/check_format.sh || status=1
  exit $status
fi

# a CTest regex matching the test cases of the THREADED programs (their gtest suites)
threaded_regex() {
  local program line suites=()
  while IFS= read -r program; do
    while IFS= read -r line; do
      case "$line" in " "* | "" | "Running main()"*) ;; *) suites+=("${line%%.*}") ;; esac
    done < <("$program" --gtest_list_tests)
  done <"$BUILD_DIR/threaded_tests.txt"
  printf '^(%s)\\.' "$(printf '%s\n' "${suites[@]}" | sort -u | paste -sd'|')"
}

case "$sanitize" in
  address,undefined | undefined,address | address | undefined) dir=build-asan ;;
  thread) dir=build-tsan ;;
  *) echo "test.sh: --sanitize '$sanitize': expected address,undefined or thread" >&2; exit 2 ;;
esac
BUILD_DIR=${FT_BUILD_DIR:-$dir}
# clang: about half gcc's compile time on this code base, and its runtimes work with Debian's
# uninstrumented libraries
export CC=${CC:-clang-14} CXX=${CXX:-clang++-14}
targets=
if [ "$sanitize" = thread ]; then targets=threaded_tests; fi
FT_CMAKE_ARGS="-DFT_SANITIZE=$sanitize -DFT_BUILD_PERF=OFF -DFT_WITH_PYTHON=OFF ${FT_CMAKE_ARGS:-}" \
  FT_BUILD_DIR="$BUILD_DIR" FT_BUILD_TARGETS="$targets" scripts/setup.sh
# the symbolizer gives file:line in every report
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && command -v llvm-symbolizer-14 >/dev/null; then
  export ASAN_SYMBOLIZER_PATH=$(command -v llvm-symbolizer-14)
  export TSAN_SYMBOLIZER_PATH=$ASAN_SYMBOLIZER_PATH UBSAN_SYMBOLIZER_PATH=$ASAN_SYMBOLIZER_PATH
fi
args=(--test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)")
if [ "$sanitize" = thread ]; then
  # Mesa's llvmpipe rasterizer threads and LibTorch's OpenMP pool are uninstrumented: TSan
  # cannot see their synchronisation and would report races inside them, so both run on the
  # calling thread (LP_NUM_THREADS=0, OMP_NUM_THREADS=1); our own threads are all checked.
  export LP_NUM_THREADS=0 OMP_NUM_THREADS=1
  args+=(-L '^fast$' -R "$(threaded_regex)")
else
  # the fast tests; slow (long kill-and-rerun loops), python (an uninstrumented interpreter
  # loading an instrumented module), browser, install, build and slurm run in the plain suite
  args+=(-L "${FT_TEST_LABELS:-^fast\$}")
fi
ctest "${args[@]}"
