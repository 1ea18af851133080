#!/usr/bin/env bash
# Reproduces the shipped forecaster checkpoints (model/checkpoints/, PROVENANCE.md there):
# generates the train split (10^4 scenes, seed 1000, disjoint from the eval seeds), then trains
# the trajectory VAE and the latent denoiser (forecaster), and the regression and raw-flow
# variants with the recipe in model/recipe.json. The two chains run side by side, with the
# thread counts the shipped checkpoints were trained with (VAE/forecaster 2, regression/raw-flow
# 1: parallel reductions can round differently with another thread count); every random choice
# depends only on (seed, stage, step), so the order does not matter. A killed run resumes where
# its last checkpoint left off when started again.
#   scripts/train.sh                 everything, into out/train-data and out/model
#   FT_TRAIN_OUT=dir scripts/train.sh
#   then: cp -r out/model/{forecaster,regression,raw-flow} model/checkpoints/
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FT_BUILD_DIR:-build}
DATA=${FT_TRAIN_DATA:-out/train-data}
OUT=${FT_TRAIN_OUT:-out/model}
SCENES=${FT_TRAIN_SCENES:-10000}
if [ ! -x "$BUILD_DIR/bin/train-forecaster" ]; then
  echo "train.sh: $BUILD_DIR/bin/train-forecaster not built (needs libtorch-dev; run scripts/setup.sh)" >&2
  exit 2
fi
if [ ! -f "$DATA/dataset.json" ]; then
  "$BUILD_DIR/bin/generate-dataset" --out "$DATA" --split train --scenes "$SCENES" --seed 1000 \
    --frames first --threads "$(nproc)"
fi
mkdir -p "$OUT"
common=(--data "$DATA" --out "$OUT" --config model/recipe.json --seed 0)
"$BUILD_DIR/bin/train-forecaster" "${common[@]}" --threads 2 --stages vae,forecaster \
  > "$OUT/train-a.log" 2>&1 &
a=$!
"$BUILD_DIR/bin/train-forecaster" "${common[@]}" --threads 1 --stages regression,raw-flow \
  > "$OUT/train-b.log" 2>&1 &
b=$!
status=0
wait "$a" || status=$?
wait "$b" || status=$?
tail -n 3 "$OUT/train-a.log" "$OUT/train-b.log"
# the forecaster's sampling setting chosen after training on a validation split (seed 3000,
# PROVENANCE.md): the motion mask's cut at p > 0.3. Sampling-time only: weights unchanged.
cfg="$OUT/forecaster/config.json"
if [ "$status" -eq 0 ] && ! grep -q '"motion_gate_threshold"' "$cfg"; then
  sed -i '0,/"sample_chunk": 64,/s//"sample_chunk": 64,\n    "motion_gate_threshold": 0.3,/' "$cfg"
fi
exit "$status"
