#!/usr/bin/env bash
# One task of the prediction array: its share of the (split, method, scene) predictions into
# the shared cache (run-benchmark --shard i/N); no leaderboard. A rerun keeps what is cached.
#SBATCH --job-name=ft-predict
#SBATCH --requeue
#SBATCH --cpus-per-task=1
#   FT_BIN   folder of the futuretracks programs;  arguments: run-benchmark flags
set -euo pipefail
exec "$FT_BIN/run-benchmark" "$@" --threads 1 \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
