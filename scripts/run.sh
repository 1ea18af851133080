#!/usr/bin/env bash
# Sets up, then runs the main job on its embedded defaults: for now, a small eval-id dataset
# (4 scenes x 16 futures, Bullet) generated into ./out/dataset.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${FT_BUILD_DIR:-build}
"$BUILD_DIR/bin/generate-dataset" --out out/dataset --split eval-id --scenes 4 --futures 16 \
  --engine bullet --seed 1 --threads "$(nproc)"
echo "dataset written to $(pwd)/out/dataset (manifest: out/dataset/dataset.json)"
