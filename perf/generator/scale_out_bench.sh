#!/usr/bin/env bash
# Figures for sizing job arrays (docs/scale-out.md), measured on this machine:
#  1. rollouts/s of one dataset generated as 1, 2 and 4 shards run at once, one thread each,
#     as the tasks of an array would run on one node (with fewer cores than shards they
#     share the cores: the figure shows the overhead of sharding, not a speed-up), and the
#     peak memory of one task;
#  2. the cost of `generate-dataset merge` for 1,000 scenes in 4 shards (median of 5).
#   perf/generator/scale_out_bench.sh [BIN_DIR]    (default: build/bin)
set -euo pipefail
bin=${1:-build/bin}
work=$(mktemp -d /tmp/ft_scale_out.XXXXXX)
trap 'rm -rf "$work"' EXIT
scenes=8 futures=16
flags=(--split eval-id --scenes $scenes --futures $futures --seed 5 --frames first --threads 1)

median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }

printf '%-8s %10s %12s %14s\n' shards "wall s" rollouts/s "peak MiB/task"
for n in 1 2 4; do
  out=$work/s$n
  start=$(date +%s.%N)
  for ((i = 0; i < n; i++)); do
    /usr/bin/time -f %M -o "$work/rss$n.$i" \
      "$bin/generate-dataset" --out "$out" "${flags[@]}" --shard "$i/$n" >/dev/null &
  done
  wait
  end=$(date +%s.%N)
  [ "$n" = 1 ] || "$bin/generate-dataset" merge "$out" >/dev/null
  peak=$(cat "$work"/rss$n.* | sort -n | tail -1)
  awk -v n=$n -v s=$start -v e=$end -v r=$((scenes * futures)) -v p="$peak" \
    'BEGIN {printf "%-8d %10.2f %12.2f %14.0f\n", n, e - s, r / (e - s), p / 1024}'
done
diff -r "$work/s1" "$work/s2" >/dev/null && diff -r "$work/s1" "$work/s4" >/dev/null &&
  echo "1, 2 and 4 shards: byte-identical datasets"

# merge: 1,000 scenes of one future each (merge reads manifests only; its cost grows with the
# number of scenes and files, not with futures)
big=$work/big
for i in 0 1 2 3; do
  "$bin/generate-dataset" --out "$big" --split eval-id --scenes 1000 --futures 1 --frames none \
    --seed 5 --threads 1 --shard "$i/4" >/dev/null &
done
wait
mkdir -p "$work/shard-manifests"
cp "$big"/dataset.shard-*.json "$work/shard-manifests/"
for _ in 1 2 3 4 5; do
  rm -f "$big/dataset.json"
  cp "$work"/shard-manifests/*.json "$big/"
  start=$(date +%s.%N)
  "$bin/generate-dataset" merge "$big" >/dev/null
  end=$(date +%s.%N)
  awk -v s=$start -v e=$end 'BEGIN {print e - s}'
done | median | awk '{printf "merge of 1000 scenes in 4 shards: %.3f s (median of 5)\n", $1}'
start=$(date +%s.%N)
"$bin/generate-dataset" --version >/dev/null
end=$(date +%s.%N)
awk -v s=$start -v e=$end 'BEGIN {printf "(generate-dataset --version: %.3f s)\n", e - s}'
ls -l "$big/dataset.json" | awk '{printf "dataset.json: %.1f MiB\n", $5 / 1048576}'
