#!/usr/bin/env bash
# One task of the generation array: its shard of the scenes (generate-dataset --shard i/N).
# A requeued or rerun task resumes: complete scenes are kept, only the rest is generated.
#SBATCH --job-name=ft-generate
#SBATCH --requeue
#SBATCH --cpus-per-task=1
#   FT_BIN   folder of the futuretracks programs;  arguments: generate-dataset flags
set -euo pipefail
exec "$FT_BIN/generate-dataset" "$@" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
