#!/usr/bin/env bash
# Where a rollout's time goes, per stage, from render_bench's own timers (CPU time, one thread):
#
#   perf/render/stage_profile.sh RENDER_BENCH [REPS]
#
# Runs RENDER_BENCH (build/perf/render_bench, or an older build's) three times, as built, with
# FT_BENCH_SHADOW_MAP=0 (no shadow pass) and with the other MSAA setting (FT_BENCH_MSAA=1 when
# the build multisamples by default, 4 when it does not), and prints medians of REPS
# repetitions (default 3): per frame the shaded picture (shadow pass, shaded pass, resolve,
# readback) and the label pass, per PNG the encoding, per rollout the physics, the frame-0 ray
# casts and the tracks (with their visibility); the shadow and MSAA costs are differences of
# the shaded-frame figures.
set -euo pipefail
[[ $# -ge 1 && $# -le 2 ]] || { echo "usage: perf/render/stage_profile.sh RENDER_BENCH [REPS]" >&2; exit 2; }
bench=$1
reps=${2:-3}
[[ -x "$bench" ]] || { echo "stage_profile.sh: '$bench' is not an executable" >&2; exit 2; }
command -v python3 >/dev/null || { echo "stage_profile.sh: python3 is needed" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
filter='BM_Physics/bullet|BM_Frame/|BM_FrameZeroRayCasts|BM_Tracks$|BM_TracksFromLabels|BM_Png/'
run() {  # run NAME [ENV=VALUE ...]
  local name=$1
  shift
  env "$@" "$bench" --benchmark_filter="$filter" --benchmark_repetitions="$reps" \
    --benchmark_out="$out/$name.json" --benchmark_out_format=json >/dev/null 2>&1 || true
}
run default
run noshadow FT_BENCH_SHADOW_MAP=0
run msaa4 FT_BENCH_MSAA=4
run msaa1 FT_BENCH_MSAA=1
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out" <<'EOF'
import json, os, sys

def medians(name):
    path = os.path.join(sys.argv[1], name + ".json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    rows = data["benchmarks"]
    medians = [b for b in rows if b.get("aggregate_name") == "median"]
    return {b["run_name"]: b["cpu_time"] * scale[b["time_unit"]]
            for b in (medians or [b for b in rows if b.get("run_type") == "iteration"])}

d, ns, m4, m1 = (medians(n) for n in ("default", "noshadow", "msaa4", "msaa1"))
rgb, labels = "BM_Frame/RgbAndLabels", "BM_Frame/LabelsOnly"
def get(m, k):
    return m.get(k)
def row(what, value, unit):
    print(f"{what:<52} {'n/a' if value is None else f'{value:8.3f}'} {unit}")

print("CPU ms, medians, one thread")
shaded = d.get(rgb) - d.get(labels) if rgb in d and labels in d else None
row("shaded picture as built (shadow+shaded+resolve+readback)", shaded, "ms/frame")
row("  of which the shadow (map, lookups, floor shadows)",
    d[rgb] - ns[rgb] if rgb in d and rgb in ns else None, "ms/frame")
row("  4x MSAA minus single-sample with edge smoothing",
    m4[rgb] - m1[rgb] if rgb in m4 and rgb in m1 else None, "ms/frame")
row("label pass (ids + depth, readback)", d.get(labels), "ms/frame")
row("label pass, ids only (a mask)", d.get("BM_Frame/IdsOnly"), "ms/frame")
row("PNG, RGB frame", d.get("BM_Png/Rgb"), "ms/frame")
row("PNG, mask", d.get("BM_Png/Mask"), "ms/frame")
row("physics (Bullet)", d.get("BM_Physics/bullet"), "ms/rollout")
row("frame-0 ray casts", d.get("BM_FrameZeroRayCasts"), "ms/scene")
# BM_Tracks: projection and ray-cast visibility; older builds: BM_TracksFromLabels (projection,
# visibility read from the label buffers)
row("tracks (24 frames)", d.get("BM_Tracks", d.get("BM_TracksFromLabels")), "ms/rollout")
EOF
