#!/usr/bin/env bash
# The cost of the optional outputs (docs/format.md, "Optional outputs"), measured side by side
# in one run on this machine:
#  1. generation throughput (rollouts/s of wall time) with the default outputs (rgb,mask) and
#     with --outputs all, runs alternating, median of REPS each, and their ratio;
#  2. the bytes per rollout of each output, from the --outputs all dataset.
#   perf/generator/outputs_bench.sh [BIN_DIR] [REPS]    (defaults: build/bin, 5)
# Environment: FT_BENCH_SCENES (2), FT_BENCH_FUTURES (8), FT_BENCH_THREADS (2), FT_BENCH_DIR
# (the file system the datasets are written to, default /tmp: --outputs all writes about 30 MB
# per rollout, so the ratio depends on how fast that file system takes new data).
set -euo pipefail
bin=${1:-build/bin}
reps=${2:-5}
scenes=${FT_BENCH_SCENES:-2} futures=${FT_BENCH_FUTURES:-8} threads=${FT_BENCH_THREADS:-2}
work=$(mktemp -d "${FT_BENCH_DIR:-/tmp}/ft_outputs_bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
flags=(--split eval-id --scenes "$scenes" --futures "$futures" --seed 11 --frames all
       --threads "$threads")
rollouts=$((scenes * futures))

median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
# wall seconds of one generation into a fresh folder
run() {
  local out=$work/$1
  shift
  rm -rf "$out"
  local start end
  start=$(date +%s.%N)
  "$bin/generate-dataset" --out "$out" "${flags[@]}" "$@" >/dev/null
  end=$(date +%s.%N)
  awk -v s="$start" -v e="$end" 'BEGIN {printf "%.3f\n", e - s}'
}

: >"$work/default.s"
: >"$work/all.s"
for ((r = 0; r < reps; r++)); do
  run default >>"$work/default.s"
  run all --outputs all >>"$work/all.s"
done
d=$(median <"$work/default.s")
a=$(median <"$work/all.s")
echo "$rollouts rollouts per run ($scenes scenes x $futures futures, 256 x 256, T = 24," \
  "frames all, $threads threads, written to $(df --output=fstype "$work" | tail -1) at" \
  "${FT_BENCH_DIR:-/tmp}), median of $reps runs each, alternating:"
awk -v d="$d" -v a="$a" -v r="$rollouts" 'BEGIN {
  printf "  default (rgb,mask): %7.3f s  %6.2f rollouts/s\n", d, r / d
  printf "  --outputs all:      %7.3f s  %6.2f rollouts/s\n", a, r / a
  printf "  throughput ratio all / default: %.3f\n", d / a }'

# bytes per rollout of each output, over every future of the --outputs all dataset: the files'
# lengths, and the space they take on disk (less where whole zero blocks were left as holes)
bytes() { find "$work/all" -path '*/frames/f*' -name "$1" -printf '%s\n' | awk '{s += $1} END {print s + 0}'; }
disk() { find "$work/all" -path '*/frames/f*' -name "$1" -printf '%b\n' | awk '{s += $1 * 512} END {print s + 0}'; }
echo "bytes per rollout (one future):      length      on disk"
for kind in "rgb:rgb_*.png" "mask:mask_*.png" "depth:depth.npy" "flow:*_flow.npy" \
  "events:events.json"; do
  awk -v k="${kind%%:*}" -v b="$(bytes "${kind#*:}")" -v d="$(disk "${kind#*:}")" -v r="$rollouts" \
    'BEGIN {printf "  %-7s %27.0f %12.0f\n", k, b / r, d / r}'
done
shared=$(find "$work/all"/eval-id -maxdepth 2 -type f -printf '%s\n' | awk '{s += $1} END {print s}')
awk -v b="$shared" -v r="$rollouts" \
  'BEGIN {printf "  scene files outside frames/ (scene.json, PNGs, .npy), per rollout: %.0f\n", b / r}'
