#!/usr/bin/env bash
# Checks that two builds make byte-identical outputs (a refactoring's promise):
#
#   scripts/check_identical.sh OLD_BUILD_DIR [NEW_BUILD_DIR (default build)]
#
# With each build's programs it makes, in a scratch folder, the same datasets (frames all,
# --outputs all, both engines, both presets: 2 scenes x 3 futures each) and two leaderboards
# on them (the built-in methods that need no checkpoint, with LibTorch the shipped
# forecaster, and an external-predictions folder); where a build has the Python package, it
# also reads the data and scores the same predictions from Python. Then it compares every
# file. The records of the commit that made a file and the timings are the only things allowed
# to differ: they are removed from dataset.json, the Python scores and the leaderboard's .json,
# .md and .html before comparing. Prints one line per output, "identical" or the first
# difference, and exits 1 when any differs.
set -euo pipefail
cd "$(dirname "$0")/.."
OLD=$(cd "${1:?usage: scripts/check_identical.sh OLD_BUILD_DIR [NEW_BUILD_DIR]}" && pwd)
NEW=$(cd "${2:-build}" && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/ft-identical.XXXXXX")
trap 'rm -rf "$WORK"' EXIT

run_side() {  # run_side(bin dir, out dir): every path relative, so the records match
  local bin=$1/bin
  mkdir -p "$2"
  (
    cd "$2"
    for engine in bullet ode; do
      for split in eval-id eval-ood; do
        "$bin/generate-dataset" --out "data-$engine" --split "$split" --scenes 2 --futures 3 \
          --engine "$engine" --frames all --outputs all --seed 77 --threads 2 > /dev/null
      done
    done
    "$bin/generate-dataset" --out data-bullet --split train --scenes 4 --seed 78 --threads 2 \
      > /dev/null
    local methods=static,nearest-neighbour,oracle-resim:bullet,oracle-resim:ode
    if "$bin/run-benchmark" --list 2>/dev/null | grep -q '^forecaster\b'; then
      methods+=,forecaster
    fi
    "$bin/run-benchmark" --data data-bullet --methods "$methods" --samples 8 \
      --trackers static --out lb --threads 2 > lb.log 2>&1
    # external predictions: the static method's cached samples, as a user's folder holds them
    for f in lb/cache/*/*/static.npy; do
      scene=$(dirname "${f#lb/cache/}")
      mkdir -p "pred/$scene"
      cp "$f" "pred/$scene/tracks.npy"
    done
    "$bin/run-benchmark" --data data-bullet --methods external:mine=pred --samples 8 \
      --trackers none --out lb-ext --threads 2 > lb-ext.log 2>&1
    # Python: the dataset reader and the scores of the same predictions, with the build's module
    if [ -d "$1/python/futuretracks" ]; then
      PYTHONPATH="$1/python" /usr/bin/python3 - > /dev/null <<'PY'
import json, pathlib
import numpy as np
import futuretracks as ft
out = {}
for split in ("eval-id", "eval-ood"):
    s = ft.open_dataset("data-bullet").split(split)
    gt = np.stack([scene.tracks for scene in s])
    pred = np.stack([np.load(f"pred/{split}/{scene.id}/tracks.npy") for scene in s])
    objects = np.stack([scene.query_objects for scene in s])
    h, w = s[0].image.shape[:2]
    out[split] = {"score": ft.score(gt, pred, objects, clip_frame=(w, h), clip_margin=1.0),
                  "visible": int(np.stack([scene.visible for scene in s]).sum()),
                  "tracks_sum": float(gt.astype(np.float64).sum())}
pathlib.Path("python").mkdir(exist_ok=True)
pathlib.Path("python/score.json").write_text(json.dumps(out, indent=1, sort_keys=True))
PY
    fi
  )
}

strip_records() {  # removes commit and timing records from the JSON and markdown outputs
  python3 - "$1" <<'PY'
import json, pathlib, re, sys
root = pathlib.Path(sys.argv[1])
def drop(o):
    if isinstance(o, dict):
        return {k: drop(v) for k, v in o.items()
                if k not in ("git_commit", "timings", "command") and not k.endswith("seconds")}
    if isinstance(o, list):
        return [drop(v) for v in o]
    return o
for p in (list(root.rglob("dataset.json")) + list(root.rglob("leaderboard.json"))
          + list(root.rglob("score.json"))):
    p.write_text(json.dumps(drop(json.loads(p.read_text())), indent=1))
for p in root.rglob("leaderboard.html"):
    p.write_text(re.sub(r"commit <code>[^<]*</code>; run took [^.]*\.", "", p.read_text()))
for p in root.rglob("leaderboard.md"):
    p.write_text("\n".join(l for l in p.read_text().splitlines()
                           if not re.search(r"commit|[0-9]+(\.[0-9]+)?\s*s\b|seconds", l)))
PY
}

run_side "$OLD" "$WORK/old"
run_side "$NEW" "$WORK/new"
status=0
for side in old new; do
  rm -rf "$WORK/$side"/lb*/cache "$WORK/$side"/*.log "$WORK/$side/pred"
  strip_records "$WORK/$side"
done
for item in data-bullet data-ode lb lb-ext python; do
  if [ ! -e "$WORK/old/$item" ] && [ ! -e "$WORK/new/$item" ]; then continue; fi
  if d=$(diff -r "$WORK/old/$item" "$WORK/new/$item" 2>&1); then
    what="$(find "$WORK/new/$item" -type f | wc -l) files"
    if [ -f "$WORK/new/$item/leaderboard.csv" ]; then  # the rows compared
      what+=": $(tail -n +2 "$WORK/new/$item/leaderboard.csv" | cut -d, -f1,2 | sort -u | tr '\n' ' ')"
    fi
    echo "$item: identical ($what)"
  else
    echo "$item: DIFFERS: $(echo "$d" | head -n 3)"
    status=1
  fi
done
exit "$status"
