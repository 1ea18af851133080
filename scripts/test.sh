#!/usr/bin/env bash
# Sets up (installs packages, builds), runs the whole CTest suite, then checks the formatting
# of every C++ file (scripts/check_format.sh).
#   FT_TEST_LABELS   a CTest label regex to restrict the run (default: everything)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${FT_BUILD_DIR:-build}
args=(--test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)")
if [ -n "${FT_TEST_LABELS:-}" ]; then args+=(-L "$FT_TEST_LABELS"); fi
status=0
ctest "${args[@]}" || status=$?
scripts/check_format.sh || status=1
exit $status
