#!/usr/bin/env bash
# Submits generation (and optionally a benchmark) as a chain of SLURM jobs joined by afterok
# dependencies: a generation array of N tasks, the merge, a prediction array of N tasks and the
# scoring job. Prints each job id.
#   scripts/slurm/submit.sh --out DIR --shards N [--wait] [--benchmark METHODS]
#                           [--bin DIR] [--samples K] -- <generate-dataset flags>
# --wait returns when the last job has ended: exit 0 only if every job succeeded.
# --bin is the folder of the programs (default: build/bin of this checkout); it, and DIR,
# must be on a file system every node sees.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out= shards= wait=0 methods= samples=64
bin=$(cd "$here/../.." && pwd)/build/bin
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --benchmark) methods=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --samples) samples=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown argument '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
if [ -z "$out" ] || ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: --out DIR and --shards N (N >= 1) are required" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
logs=$out/slurm-logs
mkdir -p "$logs"
export FT_BIN=$bin
common=(--parsable --kill-on-invalid-dep=yes --export=ALL)

gen=$(sbatch "${common[@]}" --array=0-$((shards - 1)) -o "$logs/generate-%A_%a.out" \
  "$here/generate.sbatch" --out "$out" "$@")
echo "generate: $gen"
last=$(sbatch "${common[@]}" --dependency=afterok:"$gen" -o "$logs/merge-%j.out" \
  "$here/merge.sbatch" "$out")
echo "merge: $last"
if [ -n "$methods" ]; then
  bench=(--data "$out" --methods "$methods" --samples "$samples" --out "$out/leaderboard")
  pred=$(sbatch "${common[@]}" --dependency=afterok:"$last" --array=0-$((shards - 1)) \
    -o "$logs/predict-%A_%a.out" "$here/benchmark.sbatch" "${bench[@]}")
  echo "predict: $pred"
  last=$(sbatch "${common[@]}" --dependency=afterok:"$pred" -o "$logs/score-%j.out" \
    "$here/score.sbatch" "${bench[@]}")
  echo "score: $last"
fi
if [ "$wait" = 1 ]; then
  # the last job runs only when every job before it succeeded (afterok); a failure cancels it
  while squeue -h -j "$last" 2>/dev/null | grep -q .; do sleep 1; done
  state=$(sacct -n -X -j "$last" -o State 2>/dev/null | head -1 | tr -d ' ' || true)
  if [ -z "$state" ]; then
    state=$(scontrol show job "$last" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  fi
  echo "last job $last: ${state:-unknown}"
  [ "$state" = COMPLETED ]
fi
