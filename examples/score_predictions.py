"""Writes a forecaster's predictions from Python, scores them two ways, prints the table.

    PYTHONPATH=build/python python3 examples/score_predictions.py [--data DIR --split eval-id]

Without --data a small eval set is generated first (generate-dataset, into --out, by default
.cache/futuretracks/score-example). The "forecaster" here is the simplest one: every point
stays where it is, plus a little noise per sample. Its predictions are scored by run-benchmark
reading them back as the method external:python=PREDS, and by futuretracks.score() on the
arrays in memory with the leaderboard's out-of-frame convention; the numbers agree.
"""
import argparse
import json
import os
import subprocess
from pathlib import Path

import numpy as np

import futuretracks as ft

HERE = Path(__file__).resolve().parent
# the programs of the build the package comes from (<build>/python/futuretracks -> <build>/bin)
BIN = Path(os.environ.get("FT_BIN_DIR", Path(ft.__file__).resolve().parents[2] / "bin"))
# the leaderboard's table columns, from the one metric table
METRICS = [c["key"] for c in ft.metric_columns() if c["table"]]

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
p.add_argument("--data", help="a dataset root (default: generate a small one into --out)")
p.add_argument("--split", default="eval-id")
p.add_argument("--samples", type=int, default=8, help="predicted samples K per scene")
p.add_argument("--out", default=".cache/futuretracks/score-example",
               help="where the data, predictions and report go")
p.add_argument("--preds", help="predictions folder (default: OUT/preds)")
args = p.parse_args()
out = Path(args.out)
preds = Path(args.preds or out / "preds")
if args.data is None:
    args.data = out / "data"
    subprocess.run([BIN / "generate-dataset", "--out", args.data, "--split", args.split,
                    "--scenes", "2", "--futures", "8", "--resolution", "128", "--grid", "16"],
                   check=True, stdout=subprocess.DEVNULL)

# 1. predictions: K samples per scene, float32 [K, T, G, G, 2], written for run-benchmark
split = ft.open_dataset(args.data).split(args.split)
rng = np.random.default_rng(0)
gt, pred, objects = [], [], []
for scene in split:
    query = scene.tracks[0, 0]  # frame 0 is the query grid, in every future
    k_t = (args.samples, split.frames)
    p = np.broadcast_to(query, k_t + query.shape) + rng.normal(0, 0.5, k_t + query.shape)
    p = p.astype(np.float32)
    ft.write_predictions(preds, args.split, scene.id, p)
    gt.append(scene.tracks)
    pred.append(p)
    objects.append(scene.query_objects)

# 2a. scored by run-benchmark, from the files
subprocess.run([BIN / "run-benchmark", "--data", args.data, "--splits", args.split,
                "--samples", str(args.samples), "--methods", f"external:python={preds}",
                "--out", out / "report"], check=True, stdout=subprocess.DEVNULL)
board = json.loads((out / "report" / "leaderboard.json").read_text())

# 2b. scored in Python, from the arrays in memory, under the leaderboard's out-of-frame
# convention (coordinates clamped to the frame plus `clip_margin` frames on each side)
margin = board["config"]["clip_margin"]
height, width = split[0].image.shape[:2]
clip = {} if margin is None else {"clip_frame": (width, height), "clip_margin": margin}
py = ft.score(np.stack(gt), np.stack(pred), np.stack(objects), **clip)


def find(node):
    # the metrics of our method in the leaderboard
    if isinstance(node, dict):
        if node.get("method") == "external:python" and "metrics" in node:
            return node["metrics"]
        node = list(node.values())
    for child in node if isinstance(node, list) else []:
        found = find(child)
        if found:
            return found
    return None


cli = find(board)
widths = {m: max(12, len(m) + 1) for m in METRICS}
print(f"{'':14}" + "".join(f"{m:>{widths[m]}}" for m in METRICS))
for name, row in (("python", py), ("run-benchmark", cli)):
    print(f"{name:14}" + "".join(
        f"{row[m]:{widths[m]}.4f}" if row.get(m) is not None else f"{'-':>{widths[m]}}"
        for m in METRICS))
same = all(py[m] == cli.get(m) for m in METRICS)
print("identical:", "yes" if same else "no")
