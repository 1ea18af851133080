#!/usr/bin/env bash
# Reproduces the shipped forecaster checkpoints (model/checkpoints/, PROVENANCE.md there):
# generates the train split (10^4 scenes, seed 1000, disjoint from the eval seeds), then trains
# the trajectory VAE and the latent denoiser (forecaster), and the regression and raw-flow
# variants with the recipe in model/recipe.json. The two chains run side by side, with the
# thread counts the shipped checkpoints were trained with (VAE/forecaster 2, regression/raw-flow
# 1: parallel reductions can round differently with another thread count); every random choice
# depends only on (seed, stage, step), so the order does not matter. Then the 2-frame variant
# (forecaster-2f): the same scenes kept with every frame (it conditions on frames 0 and 1), a
# denoiser trained on the VAE of the first chain. A killed run resumes where its last
# checkpoint left off when started again.
#   scripts/train.sh                 everything, into out/train-data{,-2f} and out/model{,-2f}
#   FT_TRAIN_OUT=dir scripts/train.sh
#   then: cp -r out/model/{forecaster,regression,raw-flow} model/checkpoints/
#         cp -r out/model-2f/forecaster model/checkpoints/forecaster-2f
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FT_BUILD_DIR:-build}
DATA=${FT_TRAIN_DATA:-out/train-data}
DATA_2F=${FT_TRAIN_DATA_2F:-$DATA-2f}
OUT=${FT_TRAIN_OUT:-out/model}
OUT_2F=${FT_TRAIN_OUT_2F:-$OUT-2f}
SCENES=${FT_TRAIN_SCENES:-10000}
if [ ! -x "$BUILD_DIR/bin/train-forecaster" ]; then
  echo "train.sh: $BUILD_DIR/bin/train-forecaster not built (needs libtorch-dev; run scripts/setup.sh)" >&2
  exit 2
fi
generate() {  # generate(root, frames kept, extra flags...): the train split, once
  [ -f "$1/dataset.json" ] && return 0
  "$BUILD_DIR/bin/generate-dataset" --out "$1" --split train --scenes "$SCENES" --seed 1000 \
    --frames "$2" "${@:3}" --threads "$(nproc)"
}
generate "$DATA" first
mkdir -p "$OUT"
common=(--data "$DATA" --out "$OUT" --config model/recipe.json --seed 0)
# the forecaster's sampling cut (the motion mask's p > 0.3) was chosen on a validation split
# (seed 3000, PROVENANCE.md); sampling only, the weights do not depend on it
# (the VAE and the denoiser run as two invocations, each well inside 2 h on 2 cores; the
# second starts from the first's saved state)
{ "$BUILD_DIR/bin/train-forecaster" "${common[@]}" --threads 2 --stages vae &&
  "$BUILD_DIR/bin/train-forecaster" "${common[@]}" --threads 2 --stages forecaster \
    --motion-gate-threshold 0.3; } > "$OUT/train-a.log" 2>&1 &
a=$!
"$BUILD_DIR/bin/train-forecaster" "${common[@]}" --threads 1 --stages regression,raw-flow \
  > "$OUT/train-b.log" 2>&1 &
b=$!
status=0
wait "$a" || status=$?
wait "$b" || status=$?
tail -n 3 "$OUT/train-a.log" "$OUT/train-b.log"
[ "$status" -eq 0 ] || exit "$status"

# the 2-frame variant: the same scenes (the same seed) with frame 1 of their future on disk
# (frames all, RGB only: 7.5 GB), the VAE of the first chain, a denoiser of its own
generate "$DATA_2F" all --outputs rgb
mkdir -p "$OUT_2F/state"
[ -d "$OUT_2F/state/vae" ] || cp -r "$OUT/state/vae" "$OUT_2F/state/"
"$BUILD_DIR/bin/train-forecaster" --data "$DATA_2F" --out "$OUT_2F" --config model/recipe.json \
  --seed 0 --threads 2 --stages forecaster --cond-frames 2 --motion-gate-threshold 0.3 \
  > "$OUT_2F/train.log" 2>&1 || status=$?
tail -n 2 "$OUT_2F/train.log"
exit "$status"
