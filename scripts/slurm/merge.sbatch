#!/usr/bin/env bash
# Joins the shard manifests of the generation array into dataset.json (generate-dataset merge);
# the result is byte-identical to an unsharded run.
#SBATCH --job-name=ft-merge
#SBATCH --requeue
#   FT_BIN   folder of the futuretracks programs;  argument: the dataset root
set -euo pipefail
out=$1
if ls "$out"/dataset.shard-*-of-*.json >/dev/null 2>&1; then
  exec "$FT_BIN/generate-dataset" merge "$out"
fi
test -f "$out/dataset.json"  # a requeued merge that had already finished
