#!/usr/bin/env bash
# The final scoring job: every prediction is cached, so this only scores and writes the
# leaderboard, the same as an unsharded run.
#SBATCH --job-name=ft-score
#SBATCH --requeue
#   FT_BIN   folder of the futuretracks programs;  arguments: run-benchmark flags
set -euo pipefail
exec "$FT_BIN/run-benchmark" "$@"
