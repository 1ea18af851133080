#!/usr/bin/env bash
# Side-by-side throughput of a base commit and the working tree:
#
#   perf/compare.sh BASE_COMMIT [REPS]
#
# Builds BASE_COMMIT (a detached git worktree in a cache folder, its own Release build dir,
# ccache when installed, only the speed programs) and the working tree (its Release build dir,
# FT_COMPARE_TREE_BUILD, default build/), then runs their pipeline benchmarks interleaved
# (base, tree, base, tree, ... REPS times each, default 5) and prints per benchmark the median
# of each side and the ratio tree / base, and each side's two-worker / one-worker scaling.
# A benchmark one side does not have (or that fails there) is shown as n/a.
#
# Rows (pipeline_bench: the whole generate-dataset pipeline, rollouts/s of wall time):
#   full            256 x 256, T = 24, frames all (RGB + mask PNG of every frame) + tracks,
#                   2 workers
#   tracks-only     frames first + tracks, 2 workers
#   full 1 worker   as full, 1 worker
# and, with FT_COMPARE_RENDER=1, from render_bench (rendering, tracks and PNG encoding without
# file output; its threads share llvmpipe's rasteriser as LP_NUM_THREADS leaves it):
#   render full t1 / t2   BM_FullRollout on 1 and 2 threads (rollouts/s)
#
# Environment: FT_COMPARE_DIR (cache folder, default ~/.cache/futuretracks-compare),
# FT_COMPARE_TREE_BUILD (the tree's build dir), FT_COMPARE_JOBS (build jobs, default 2),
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
base_build=$cache/${base:0:12}/build
command -v python3 >/dev/null || { echo "compare.sh: python3 is needed to read the results" >&2; exit 2; }

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# Builds whichever of pipeline_bench and render_bench the build dir $2 (source $1) defines.
build_benches() {
  local src=$1 dir=$2 targets=() t
  local available
  available=$(cmake --build "$dir" --target help 2>/dev/null || true)
  for t in pipeline_bench render_bench; do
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

# rows: label | program | benchmark filter | FT_BENCH_THREADS | counter
rows=("full|pipeline|^BM_FullPipeline/|2|rollouts/s"
  "tracks-only|pipeline|^BM_TracksOnly/|2|rollouts/s"
  "full 1 worker|pipeline|^BM_FullPipeline/|1|rollouts/s")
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
echo "niceness: ${FT_COMPARE_NICE:-0}; load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for ((r = 1; r <= reps; ++r)); do
  for row in "${rows[@]}"; do
    IFS='|' read -r label prog filter threads counter <<<"$row"
    for side in base tree; do
      exe=${bin[$side,$prog]}
      out="$results/${side}.${label// /_}.$r.json"
      [[ -n "$exe" ]] || continue
      echo "rep $r/$reps: $side $label" >&2
      FT_BENCH_THREADS=$threads "${runner[@]}" "$exe" --benchmark_filter="$filter" \
        --benchmark_out="$out" --benchmark_out_format=json >/dev/null 2>&1 || rm -f "$out"
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

python3 - "$results" "$reps" "${base:0:12}" "$(git -C "$root" describe --always --dirty)" \
  "${rows[@]}" <<'EOF'
import glob, json, os, statistics, sys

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
for label, _, _, _, counter in rows:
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
EOF
