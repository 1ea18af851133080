#!/usr/bin/env bash
# Joins the shard manifests of the generation array into dataset.json (generate-dataset merge);
# the result is byte-identical to an unsharded run. A requeued merge that had finished finds
# nothing left to merge and succeeds.
#SBATCH --job-name=ft-merge
#SBATCH --requeue
#   FT_BIN   folder of the futuretracks programs;  argument: the dataset root
set -euo pipefail
exec "$FT_BIN/generate-dataset" merge "$1"
