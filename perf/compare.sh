#!/usr/bin/env bash
# Side-by-side throughput of a base commit and the working tree:
#
#   perf/compare.sh BASE_COMMIT [REPS]
#
# Builds BASE_COMMIT (a detached git worktree in a cache folder, a Release build dir build/
# inside it, ccache when installed, only the speed programs and generate-dataset) and the working tree
# (its Release build dir, FT_COMPARE_TREE_BUILD, default build/), then runs every row
# interleaved (base, tree, base, tree, ... REPS times each, default 5) and prints per row the
# median of each side and the ratio tree / base, each side's two-worker / one-worker scaling,
# and each side's per-rollout cost with the 100k-triangle user mesh over that with the
# 1k-triangle one. A row one side does not have (a benchmark or a flag it lacks, or a run that
# fails there) is shown as n/a.
#
# Rows from pipeline_bench (the whole generate-dataset pipeline, rollouts/s of wall time):
#   full            256 x 256, T = 24, frames all (RGB + mask PNG of every frame) + tracks,
#                   2 workers
#   tracks-only     frames first + tracks, 2 workers
#   full 1 worker   as full, 1 worker
# Rows from generate-dataset itself (rollouts/s of wall time, 2 threads, --seed 424242,
# FT_COMPARE_SCENES scenes x FT_COMPARE_FUTURES futures, default 4 x 16):
#   id all, id first       --split eval-id (preset movi-a), --frames all / first
#   ood all, ood first     --split eval-ood (preset movi-a-ood), --frames all / first
#   id outputs all         --split eval-id --frames all --outputs all (depth, flow, events)
#   mesh 1k, mesh 100k     --split train (movi-a) --frames first with --mesh-dir holding one
#                          closed UV sphere of 988 / 99,898 triangles (perf/tools/sphere_mesh.py),
#                          2 scenes x 8 futures
#   mesh 1k long, 100k long  the same scenes with 32 futures each: the time they take beyond
#                          the 8-future rows', over the 48 rollouts more, is the per-rollout cost
#                          without the once-per-run set-up (mesh import, validation, hull)
# and, with FT_COMPARE_RENDER=1, from render_bench (rendering, tracks and PNG encoding without
# file output; its threads share llvmpipe's rasteriser as LP_NUM_THREADS leaves it):
#   render full t1 / t2   BM_FullRollout on 1 and 2 threads (rollouts/s)
#
# Environment: FT_COMPARE_DIR (cache folder, default ~/.cache/futuretracks-compare),
# FT_COMPARE_TREE_BUILD (the tree's build dir), FT_COMPARE_JOBS (build jobs, default 2),
# FT_COMPARE_SCENES and FT_COMPARE_FUTURES (the generate-dataset rows' size),
# FT_COMPARE_ROWS (a regular expression: only the rows whose label matches),
# FT_COMPARE_RENDER=1 to add the render_bench rows, FT_COMPARE_NICE=N (e.g. -15, as root) to
# run the benchmarks at that niceness and scheduling-group niceness, which on a machine that
# other jobs share comes close to an idle machine's figures (scaling included; without it a
# busy machine's fair share per group hides what a second worker gives).
set -euo pipefail

usage() {
  echo "usage: perf/compare.sh BASE_COMMIT [REPS]" >&2
  exit 2
}
[[ $# -ge 1 && $# -le 2 ]] || usage
reps=${2:-5}
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || { echo "compare.sh: REPS must be a positive integer, got '$reps'" >&2; exit 2; }

root=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
base=$(git -C "$root" rev-parse --verify --quiet "$1^{commit}") ||
  { echo "compare.sh: '$1' is not a commit of $root" >&2; exit 2; }
cache=${FT_COMPARE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/futuretracks-compare}
jobs=${FT_COMPARE_JOBS:-2}
tree_build=${FT_COMPARE_TREE_BUILD:-$root/build}
[[ "$tree_build" = /* ]] || tree_build=$root/$tree_build
base_src=$cache/${base:0:12}/src
# the base's build dir sits inside its worktree as build/ does in the working tree, so with
# ccache the objects of files that did not change come from the tree's build
base_build=$base_src/build
command -v python3 >/dev/null || { echo "compare.sh: python3 is needed to read the results" >&2; exit 2; }

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# Builds whichever of pipeline_bench, render_bench and generate-dataset the build dir $2
# (source $1) defines.
build_benches() {
  local src=$1 dir=$2 targets=() t
  local available
  available=$(cmake --build "$dir" --target help 2>/dev/null || true)
  for t in pipeline_bench render_bench generate-dataset; do
    if grep -qE "(^|[ .:])$t($|[ :])" <<<"$available"; then targets+=("$t"); fi
  done
  if [[ ${#targets[@]} -eq 0 ]]; then
    echo "compare.sh: $dir defines neither pipeline_bench nor render_bench" >&2
    return 1
  fi
  echo "building ${targets[*]} in $dir" >&2
  CCACHE_BASEDIR=$src cmake --build "$dir" --target "${targets[@]}" -j"$jobs" >"$dir/compare-build.log" 2>&1 ||
    { echo "compare.sh: build failed, see $dir/compare-build.log" >&2; return 1; }
}

# The base: a detached worktree of the commit (kept for the next run) and its build dir.
if [[ ! -e "$base_src/.git" ]]; then
  mkdir -p "$(dirname "$base_src")"
  git -C "$root" worktree prune
  git -C "$root" worktree add --detach "$base_src" "$base" >/dev/null
fi
if [[ ! -f "$base_build/CMakeCache.txt" ]]; then
  echo "configuring $base_build" >&2
  CCACHE_BASEDIR=$base_src cmake -S "$base_src" -B "$base_build" -DCMAKE_BUILD_TYPE=Release \
    -DFT_BUILD_TESTS=OFF -DFT_BUILD_PERF=ON "${launcher[@]}" >"$cache/${base:0:12}/configure.log" 2>&1 ||
    { echo "compare.sh: configuring the base failed, see $cache/${base:0:12}/configure.log" >&2; exit 1; }
fi
build_benches "$base_src" "$base_build"

# The working tree, in its own Release build dir.
if [[ ! -f "$tree_build/CMakeCache.txt" ]]; then
  echo "configuring $tree_build" >&2
  CCACHE_BASEDIR=$root cmake -S "$root" -B "$tree_build" -DCMAKE_BUILD_TYPE=Release \
    "${launcher[@]}" >/dev/null
fi
if ! grep -q '^CMAKE_BUILD_TYPE:[A-Z]*=Release$' "$tree_build/CMakeCache.txt"; then
  echo "compare.sh: $tree_build is not a Release build; set FT_COMPARE_TREE_BUILD to one" >&2
  exit 2
fi
build_benches "$root" "$tree_build"

find_bench() { find "$1" -type f -name "$2" -perm -u+x 2>/dev/null | head -1; }
declare -A bin
bin[base,pipeline]=$(find_bench "$base_build" pipeline_bench)
bin[tree,pipeline]=$(find_bench "$tree_build" pipeline_bench)
bin[base,render]=$(find_bench "$base_build" render_bench)
bin[tree,render]=$(find_bench "$tree_build" render_bench)
bin[base,gen]=$(find_bench "$base_build" generate-dataset)
bin[tree,gen]=$(find_bench "$tree_build" generate-dataset)
scenes=${FT_COMPARE_SCENES:-4}
futures=${FT_COMPARE_FUTURES:-16}

# rows: label | program | benchmark filter | FT_BENCH_THREADS | counter
rows=("full|pipeline|^BM_FullPipeline/|2|rollouts/s"
  "tracks-only|pipeline|^BM_TracksOnly/|2|rollouts/s"
  "full 1 worker|pipeline|^BM_FullPipeline/|1|rollouts/s"
  "id all|gen|--split eval-id --frames all|2|rollouts/s"
  "id first|gen|--split eval-id --frames first|2|rollouts/s"
  "ood all|gen|--split eval-ood --frames all|2|rollouts/s"
  "ood first|gen|--split eval-ood --frames first|2|rollouts/s"
  "id outputs all|gen|--split eval-id --frames all --outputs all|2|rollouts/s"
  "mesh 1k|gen|--split train --frames first --mesh-dir @mesh1k --scenes 2 --futures 8|2|rollouts/s"
  "mesh 100k|gen|--split train --frames first --mesh-dir @mesh100k --scenes 2 --futures 8|2|rollouts/s"
  "mesh 1k long|gen|--split train --frames first --mesh-dir @mesh1k --scenes 2 --futures 32|2|rollouts/s"
  "mesh 100k long|gen|--split train --frames first --mesh-dir @mesh100k --scenes 2 --futures 32|2|rollouts/s")
if [[ "${FT_COMPARE_RENDER:-0}" != 0 ]]; then
  rows+=("render full t1|render|^BM_FullRollout/real_time/threads:1$|0|rollouts/s"
    "render full t2|render|^BM_FullRollout/real_time/threads:2$|0|rollouts/s")
fi

runner=()
if [[ -n "${FT_COMPARE_NICE:-}" ]]; then
  echo "$FT_COMPARE_NICE" >"/proc/$$/autogroup" 2>/dev/null ||
    echo "compare.sh: cannot set the scheduling group's niceness" >&2
  runner=(nice -n "$FT_COMPARE_NICE")
fi
results=$(mktemp -d)
trap 'rm -rf "$results"' EXIT
for n in 1k:1000 100k:100000; do
  mkdir -p "$results/mesh${n%%:*}"
  python3 "$root/perf/tools/sphere_mesh.py" "${n#*:}" "$results/mesh${n%%:*}/sphere.obj"
done

# One generate-dataset run of row arguments $2 with program $1, on $3 threads: writes its
# rollouts/s of wall time to $4 in Google Benchmark's JSON shape, nothing when it fails.
# A row that names its own --scenes and --futures keeps them.
run_generate() {
  local exe=$1 args=$2 threads=$3 out=$4 data=$results/data start end n
  args=${args//@mesh/$results/mesh}
  [[ "$args" == *--scenes* ]] || args+=" --scenes $scenes --futures $futures"
  n=$(($(sed -E 's/.*--scenes ([0-9]+).*/\1/' <<<"$args") * $(sed -E 's/.*--futures ([0-9]+).*/\1/' <<<"$args")))
  rm -rf "$data"
  start=$(date +%s%N)
  # shellcheck disable=SC2086  # the row's arguments are words
  if "${runner[@]}" "$exe" --out "$data" $args --seed 424242 --threads "$threads" >/dev/null 2>&1; then
    end=$(date +%s%N)
    python3 -c 'import sys; n, ns = int(sys.argv[1]), int(sys.argv[2]); print(
      "{\"benchmarks\": [{\"rollouts/s\": %.6f}]}" % (n / (ns * 1e-9)))' \
      "$n" "$((end - start))" >"$out"
  fi
  rm -rf "$data"
}

echo "niceness: ${FT_COMPARE_NICE:-0}; load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for ((r = 1; r <= reps; ++r)); do
  for row in "${rows[@]}"; do
    IFS='|' read -r label prog filter threads counter <<<"$row"
    [[ -z "${FT_COMPARE_ROWS:-}" || "$label" =~ $FT_COMPARE_ROWS ]] || continue
    for side in base tree; do
      exe=${bin[$side,$prog]}
      out="$results/${side}.${label// /_}.$r.json"
      [[ -n "$exe" ]] || continue
      echo "rep $r/$reps: $side $label" >&2
      if [[ $prog == gen ]]; then
        run_generate "$exe" "$filter" "$threads" "$out"
        continue
      fi
      FT_BENCH_THREADS=$threads "${runner[@]}" "$exe" --benchmark_filter="$filter" \
        --benchmark_out="$out" --benchmark_out_format=json >/dev/null 2>&1 || rm -f "$out"
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

python3 - "$results" "$reps" "${base:0:12}" "$(git -C "$root" describe --always --dirty)" \
  "${rows[@]}" <<'EOF'
import glob, json, os, re, statistics, sys

results, reps, base, tree = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
rows = [r.split("|") for r in sys.argv[5:]]

def values(side, label, counter):
    out = []
    for path in glob.glob(os.path.join(results, f"{side}.{label.replace(' ', '_')}.*.json")):
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, ValueError):
            continue
        for b in data.get("benchmarks", []):
            if b.get("run_type", "iteration") == "iteration" and counter in b \
                    and not b.get("error_occurred"):
                out.append(float(b[counter]))
                break
    return out

med = {}
print(f"base {base} vs tree {tree}: medians of {reps} interleaved runs")
print(f"{'benchmark':<16} {'base':>10} {'tree':>10} {'tree/base':>10}  unit")
selected = os.environ.get("FT_COMPARE_ROWS", "")
for label, _, _, _, counter in rows:
    if selected and not re.search(selected, label):
        continue
    b, t = values("base", label, counter), values("tree", label, counter)
    mb = statistics.median(b) if b else None
    mt = statistics.median(t) if t else None
    med[label] = (mb, mt)
    fmt = lambda v: f"{v:10.2f}" if v is not None else f"{'n/a':>10}"
    ratio = f"{mt / mb:10.2f}" if mb and mt else f"{'n/a':>10}"
    print(f"{label:<16} {fmt(mb)} {fmt(mt)} {ratio}  {counter} (runs {len(b)}/{len(t)})")

def scaling(two, one):
    if two not in med or one not in med:
        return
    parts = []
    for side, k in (("base", 0), ("tree", 1)):
        a, b = med[two][k], med[one][k]
        parts.append(f"{side} {a / b:.2f}" if a and b else f"{side} n/a")
    print(f"scaling {two} / {one}: " + ", ".join(parts))

scaling("full", "full 1 worker")
scaling("render full t2", "render full t1")
# the whole run's cost per rollout is 1 / rate: the 100k mesh's over the 1k mesh's
if "mesh 1k" in med and "mesh 100k" in med:
    parts = []
    for side, k in (("base", 0), ("tree", 1)):
        small, large = med["mesh 1k"][k], med["mesh 100k"][k]
        parts.append(f"{side} {small / large:.2f}" if small and large else f"{side} n/a")
    print("whole-run cost per rollout, mesh 100k / mesh 1k: " + ", ".join(parts))
# per-rollout cost beyond the set-up: (time of 2 x 32 - time of 2 x 8) / 48 rollouts
def marginal(mesh, k):
    short, long_ = med.get(f"mesh {mesh}"), med.get(f"mesh {mesh} long")
    if not short or not long_ or not short[k] or not long_[k]:
        return None
    return (64 / long_[k] - 16 / short[k]) / 48
if "mesh 1k long" in med and "mesh 100k long" in med:
    parts = []
    for side, k in (("base", 0), ("tree", 1)):
        small, large = marginal("1k", k), marginal("100k", k)
        parts.append(f"{side} {1e3 * small:.1f} / {1e3 * large:.1f} ms = {large / small:.2f}"
                     if small and large else f"{side} n/a")
    print("per-rollout cost beyond set-up, mesh 1k / mesh 100k: " + ", ".join(parts))
EOF
