#!/usr/bin/env python3
"""Independent NumPy re-implementation of the TAP-Vid point-tracking metrics, compared with
`run-benchmark track-score` on random inputs.

Written from the published definitions (docs/tapvid.md), not from any implementation:
  - queries are the frame-0 points ("first" query mode), so frames 1..T-1 are evaluated;
  - occlusion accuracy: share of evaluated entries whose predicted visibility equals the truth;
  - pts_within_d: among truly visible evaluated entries, the share predicted strictly closer
    than d pixels (squared distance < d^2) in a 256 x 256 frame;
  - jaccard_d = TP / (truly visible + FP), TP = visible, predicted visible and within d,
    FP = predicted visible and (occluded or not within d);
  - average_jaccard / average_pts_within_thresh: means over d in {1, 2, 4, 8, 16};
  - every key is computed per video and averaged over the videos;
  - subset "moving": points whose true position leaves a 1 px disc (256 frame) around its
    frame-0 position at some frame; a video with no such point is not scored.
Tolerance: 1e-9 absolute on every key, overall and per video.
Exit status: 0 pass, 1 mismatch, 77 skipped (NumPy missing; CTest SKIP_RETURN_CODE).
"""
import argparse
import json
import os
import subprocess
import sys

try:
    import numpy as np
except ImportError:  # pragma: no cover - environment without numpy
    print("crosscheck_tapvid.py: numpy is not available, skipping")
    sys.exit(77)

THRESHOLDS = (1, 2, 4, 8, 16)
TOLERANCE = 1e-9


def reference_video(gt_xy, gt_vis, pr_xy, pr_vis, keep, sx, sy):
    """The metrics of one video. gt_xy, pr_xy [T, P, 2]; gt_vis, pr_vis bool [T, P];
    keep bool [P] (the subset); (sx, sy) the scale to the 256 x 256 frame."""
    frames = np.arange(gt_xy.shape[0])
    evaluated = (frames[:, None] >= 1) & keep[None, :]   # query frame 0 left out
    scale = np.array([sx, sy], dtype=np.float64)
    d = pr_xy.astype(np.float64) * scale - gt_xy.astype(np.float64) * scale
    sq = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1]
    n_eval = evaluated.sum()
    out = {"occlusion_accuracy": ((gt_vis == pr_vis) & evaluated).sum() / n_eval}
    vis_eval = gt_vis & evaluated
    within_all, jac_all = [], []
    for th in THRESHOLDS:
        close = sq < float(th) ** 2
        n_vis = vis_eval.sum()
        within = (close & vis_eval).sum() / n_vis if n_vis else float("nan")
        tp = (close & vis_eval & pr_vis).sum()
        fp = (pr_vis & evaluated & (~gt_vis | ~close)).sum()
        jac = tp / (n_vis + fp) if (n_vis + fp) else float("nan")
        out[f"pts_within_{th}"] = float(within)
        out[f"jaccard_{th}"] = float(jac)
        within_all.append(within)
        jac_all.append(jac)
    out["average_jaccard"] = float(np.mean(jac_all))
    out["average_pts_within_thresh"] = float(np.mean(within_all))
    out["occlusion_accuracy"] = float(out["occlusion_accuracy"])
    return out


def reference(gt_xy, gt_vis, pr_xy, pr_vis, subset, size):
    """Per-video metrics and their mean, for arrays [V, T, Gy, Gx, (2)]."""
    v, t = gt_xy.shape[:2]
    p = gt_xy.shape[2] * gt_xy.shape[3]
    sx, sy = 256.0 / size[0], 256.0 / size[1]
    g = gt_xy.reshape(v, t, p, 2)
    q = pr_xy.reshape(v, t, p, 2)
    gv = gt_vis.reshape(v, t, p).astype(bool)
    qv = pr_vis.reshape(v, t, p).astype(bool)
    per_video, scored = [], []
    for i in range(v):
        if subset == "moving":
            g64 = g[i].astype(np.float64) * np.array([sx, sy])
            disp = g64 - g64[0:1]
            keep = ((disp[..., 0] ** 2 + disp[..., 1] ** 2) > 1.0).any(axis=0)
        else:
            keep = np.ones(p, dtype=bool)
        if not keep.any():
            continue
        per_video.append(reference_video(g[i], gv[i], q[i], qv[i], keep, sx, sy))
        scored.append(i)
    mean = {k: float(np.mean([m[k] for m in per_video])) for k in per_video[0]}
    return mean, per_video, scored


def make_case(rng, videos, frames, gy, gx, size, still_video):
    """Random-walk true tracks (some points never move), noisy predictions spanning every
    threshold, and random visibilities correlated with the truth."""
    w, h = size
    gxs, gys = np.meshgrid((np.arange(gx) + 0.5) * w / gx, (np.arange(gy) + 0.5) * h / gy)
    gt = np.zeros((videos, frames, gy, gx, 2), dtype=np.float32)
    for i in range(videos):
        x = np.stack([gxs, gys], axis=-1)
        mobile = rng.random((gy, gx)) < 0.5
        if still_video and i == videos - 1:
            mobile[:] = False
        gt[i, 0] = x
        for f in range(1, frames):
            x = x + rng.normal(0.0, 3.0, size=x.shape) * mobile[..., None]
            gt[i, f] = x
    scale = rng.choice([0.3, 1.0, 2.5, 6.0, 12.0, 40.0], size=(videos, frames, gy, gx, 1))
    pred = (gt + rng.normal(0.0, 1.0, size=gt.shape) * scale * (w / 256.0)).astype(np.float32)
    pred[:, 0] = gt[:, 0]
    gt_vis = (rng.random((videos, frames, gy, gx)) < 0.8).astype(np.uint8)
    flip = rng.random(gt_vis.shape) < 0.2
    pr_vis = np.where(flip, 1 - gt_vis, gt_vis).astype(np.uint8)
    gt_vis[:, 0] = 1
    return gt, gt_vis, pred, pr_vis


def run_case(args, name, rng, videos, frames, gy, gx, size, subset, still_video=False):
    gt, gv, pr, pv = make_case(rng, videos, frames, gy, gx, size, still_video)
    files = {}
    for key, arr in (("gt", gt), ("gv", gv), ("pr", pr), ("pv", pv)):
        files[key] = os.path.join(args.workdir, f"{name}_{key}.npy")
        np.save(files[key], arr)
    out = os.path.join(args.workdir, f"{name}.json")
    cmd = [args.run_benchmark, "track-score", "--gt-tracks", files["gt"], "--gt-visible",
           files["gv"], "--pred-tracks", files["pr"], "--pred-visible", files["pv"],
           "--json", out, "--subset", subset]
    if tuple(size) != (256, 256):
        cmd += ["--size", f"{size[0]},{size[1]}"]
    subprocess.run(cmd, check=True)
    with open(out) as f:
        got = json.load(f)
    mean, per_video, scored = reference(gt, gv, pr, pv, subset, size)

    worst = 0.0
    for key, want in mean.items():
        worst = max(worst, abs(got[key] - want))
    if [v["video"] for v in got["per_video"]] != scored:
        print(f"{name}: scored videos {[v['video'] for v in got['per_video']]} != {scored}")
        return False
    for g, want in zip(got["per_video"], per_video):
        for key, value in want.items():
            worst = max(worst, abs(g[key] - value))
    ok = worst <= TOLERANCE
    print(f"{name}: {videos} videos x {frames} frames x {gy}x{gx}, size {size}, subset {subset}: "
          f"max |difference| {worst:.3g} {'ok' if ok else 'MISMATCH'}; "
          f"average_jaccard {mean['average_jaccard']:.6f}, "
          f"occlusion_accuracy {mean['occlusion_accuracy']:.6f}")
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--run-benchmark", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    rng = np.random.default_rng(20240917)
    ok = True
    ok &= run_case(args, "square_all", rng, 5, 12, 8, 8, (256, 256), "all")
    ok &= run_case(args, "square_moving", rng, 5, 12, 8, 8, (256, 256), "moving", True)
    ok &= run_case(args, "wide_all", rng, 4, 9, 6, 10, (320, 240), "all")
    ok &= run_case(args, "wide_moving", rng, 4, 9, 6, 10, (320, 240), "moving", True)
    ok &= run_case(args, "small_all", rng, 3, 2, 3, 5, (512, 128), "all")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
