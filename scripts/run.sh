#!/usr/bin/env bash
# Sets up (packages, configure, build: scripts/setup.sh), then runs the benchmark's embedded
# default: a small eval-id set generated once into ./.cache/futuretracks/default-eval, every
# built-in method, the leaderboard in ./leaderboard (docs/benchmark.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${FT_BUILD_DIR:-build}
"$BUILD_DIR/bin/run-benchmark"
echo "leaderboard: $(pwd)/leaderboard/leaderboard.html (also leaderboard.md, .csv, .json)"
