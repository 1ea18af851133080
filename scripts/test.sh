#!/usr/bin/env bash
# Sets up (installs packages, builds), then runs the whole CTest suite.
#   FT_TEST_LABELS   a CTest label regex to restrict the run (default: everything)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${FT_BUILD_DIR:-build}
args=(--test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)")
if [ -n "${FT_TEST_LABELS:-}" ]; then args+=(-L "$FT_TEST_LABELS"); fi
ctest "${args[@]}"
