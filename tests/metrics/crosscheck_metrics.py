#!/usr/bin/env python3
"""Independent NumPy re-implementation of every metric in docs/metrics.md, compared with the
output of `run-benchmark score` on generated inputs.

The FVMD steps are re-derived from docs/metrics.md and the public reference code's description
(clips, velocity/acceleration, 4x4x4 cubes, 8-bin histograms), computed clip by clip in the
full 1024-dimensional feature space, and the Frechet distance uses the general (non-symmetric)
eigenvalues of (S1 + eps I)(S2 + eps I), i.e. tr sqrtm as the reference's scipy.linalg.sqrtm
sees it. The C++ library instead works per frame, in a compact 640-dimensional basis for the
`reference` variant, in the sample span for small sets, and with a Cholesky-symmetrised
eigenproblem, so agreement checks those shortcuts too.

Tolerances: 1e-6 relative for the MSE-type metrics (and kappa, lrtl, the energy distance), 1e-4
for FVMD. One case throws a few points far outside the frame and scores with --clip-frame: the
NumPy side clamps the arrays itself first.
Exit status: 0 pass, 1 mismatch, 77 skipped (NumPy missing; CTest SKIP_RETURN_CODE).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:  # pragma: no cover - environment without numpy
    print("crosscheck_metrics.py: numpy is not available, skipping")
    sys.exit(77)

EPS = 1e-5
CLIP = 16


# ---------------------------------------------------------------- generated inputs
def make_tracks(rng, scenes, samples, frames, gh, gw, objects):
    """Random-walk track grids [S, K, T, Gy, Gx, 2] (float32, pixels on a 256 image).

    Each object moves as a rigid body (translation and rotation random walks) plus a little
    per-point jitter; the floor (id 0) jitters in place. A few points move along one axis
    only (exact bin edges), and one sample takes a jump > 255 px (weight clamp).
    """
    ys, xs = np.meshgrid(np.linspace(20.0, 236.0, gh), np.linspace(20.0, 236.0, gw),
                         indexing="ij")
    out = np.zeros((scenes, samples, frames, gh, gw, 2))
    for s in range(scenes):
        for k in range(samples):
            x = np.stack([xs, ys], axis=-1).copy()
            out[s, k, 0] = x
            vel = rng.normal(0.0, 2.0, size=(objects[s].max() + 1, 2))
            omega = rng.normal(0.0, 0.02, size=objects[s].max() + 1)
            for t in range(1, frames):
                vel += rng.normal(0.0, 0.7, size=vel.shape)
                omega += rng.normal(0.0, 0.01, size=omega.shape)
                nxt = x.copy()
                for o in range(objects[s].max() + 1):
                    m = objects[s] == o
                    if o == 0:
                        nxt[m] += rng.normal(0.0, 0.3, size=(m.sum(), 2))
                        continue
                    c = x[m].mean(axis=0)
                    ca, sa = math.cos(omega[o]), math.sin(omega[o])
                    rel = x[m] - c
                    rot = np.stack([ca * rel[:, 0] - sa * rel[:, 1],
                                    sa * rel[:, 0] + ca * rel[:, 1]], axis=-1)
                    nxt[m] = c + rot + vel[o] + rng.normal(0.0, 0.05, size=(m.sum(), 2))
                # axis-aligned movers: exact bin edges for atan2
                nxt[0, 0] = x[0, 0] + np.array([0.0, 1.5])
                nxt[0, 1] = x[0, 1] + np.array([-2.0, 0.0])
                x = nxt
                out[s, k, t] = x
        out[s, 0, frames - 1, gh - 1, gw - 1] += 400.0  # a jump beyond the 255 px clamp
    return out.astype(np.float32)


def make_objects(rng, scenes, gh, gw, dtype):
    """Object ids [S, Gy, Gx]: 3 rectangles of ids 1..3 on the floor (0), plus a tiny id 4."""
    obj = np.zeros((scenes, gh, gw), dtype=np.int64)
    for s in range(scenes):
        for o in range(1, 4):
            h, w = rng.integers(2, gh // 2 + 1), rng.integers(2, gw // 2 + 1)
            y0, x0 = rng.integers(0, gh - h + 1), rng.integers(0, gw - w + 1)
            obj[s, y0:y0 + h, x0:x0 + w] = o
        obj[s, gh - 1, 0] = 4  # 1 point: never scored
    return obj.astype(dtype)


# ---------------------------------------------------------------- metrics
def mse(a, b):
    """Mean over future frames t >= 1 and grid points of ||a - b||^2 (float64)."""
    d = a[1:].astype(np.float64) - b[1:].astype(np.float64)
    return float((d ** 2).sum(axis=-1).mean())


def mse_metrics(gt, pred):
    best, cover, mean, meant = [], [], [], []
    for s in range(gt.shape[0]):
        m = np.array([[mse(pred[s, i], gt[s, j]) for j in range(gt.shape[1])]
                      for i in range(pred.shape[1])])
        best.append(m.min())
        cover.append(m.min(axis=0).mean())
        mean.append(m.mean())
        mt = pred[s].astype(np.float64).mean(axis=0)
        meant.append(np.mean([mse(mt, gt[s, j]) for j in range(gt.shape[1])]))
    return {"best_of_k": np.mean(best), "mse_min": np.mean(cover),
            "mse_mean": np.mean(mean), "mse_meant": np.mean(meant)}


def energy_distance(gt, pred):
    """Unbiased energy distance per scene with d = sqrt(mse), averaged over scenes."""
    def distances(a, b):  # [Ka, Kb] RMS distances over the future frames and grid points
        a = a[:, 1:].reshape(a.shape[0], -1, 2).astype(np.float64)
        b = b[:, 1:].reshape(b.shape[0], -1, 2).astype(np.float64)
        sq = ((a[:, None] - b[None]) ** 2).sum(axis=-1).mean(axis=-1)
        return np.sqrt(sq)
    vals = []
    for s in range(gt.shape[0]):
        x, y = pred[s], gt[s]
        k, f = x.shape[0], y.shape[0]
        xx, yy = distances(x, x), distances(y, y)
        vals.append(2 * distances(x, y).mean() - (xx.sum() - np.trace(xx)) / (k * (k - 1))
                    - (yy.sum() - np.trace(yy)) / (f * (f - 1)))
    return float(np.mean(vals))


def kappa(tracks):
    vals = []
    for s in range(tracks.shape[0]):
        x = tracks[s].astype(np.float64)
        vals.append(((x - x.mean(axis=0)) ** 2).sum(axis=-1).mean())
    return float(np.mean(vals))


def lrtl(pred, objects):
    vals = []
    S, K, T, gh, gw, _ = pred.shape
    for s in range(S):
        ids = objects[s].reshape(-1).astype(np.int64)
        for k in range(K):
            flat = pred[s, k].astype(np.float64).reshape(T, gh * gw, 2)
            for o in sorted(set(ids.tolist()) - {0}):
                pts = np.nonzero(ids == o)[0]
                if len(pts) < 8:
                    continue
                m = np.concatenate([flat[:, pts, 0].T, flat[:, pts, 1].T], axis=1)  # n x 2T
                sv = np.linalg.svd(m, compute_uv=False)
                vals.append(math.sqrt(float((sv[5:] ** 2).sum())))
    return float(np.mean(vals)) if vals else float("nan")


def histograms(field, ch, cw):
    """field: [N, 16, Gy, Gx, 2] -> [N, 512] cube histograms (block, cell row, col, bin)."""
    n = field.shape[0]
    f = field[:, :, :4 * ch, :4 * cw, :]
    f = f.reshape(n, 4, 4, 4, ch, 4, cw, 2)          # N, block, frame, crow, y, ccol, x, 2
    f = f.transpose(0, 1, 3, 5, 2, 4, 6, 7)          # N, block, crow, ccol, frame, y, x, 2
    f = f.reshape(n, 64, -1, 2)
    ang = np.arctan2(f[..., 0], f[..., 1])
    b = np.clip((ang + np.pi) // (2 * np.pi / 8), 0, 7).astype(np.int64)
    mag = np.sqrt(f[..., 0] ** 2 + f[..., 1] ** 2)
    w = np.ceil(np.clip(np.log2(np.minimum(mag, 255.0) + 1.0), 0, 8)) / 8.0
    idx = (np.arange(n)[:, None, None] * 64 + np.arange(64)[None, :, None]) * 8 + b
    hist = np.zeros(n * 64 * 8)
    np.add.at(hist, idx.reshape(-1), w.reshape(-1))
    return hist.reshape(n, 512)


def fvmd_features(tracks, accel):
    """tracks [K, T, Gy, Gx, 2] -> [K * (T - 15), 1024]."""
    K, T, gh, gw, _ = tracks.shape
    x = tracks.astype(np.float64)
    clips = np.stack([x[:, c:c + CLIP] for c in range(T - CLIP + 1)], axis=1)
    clips = clips.reshape(-1, CLIP, gh, gw, 2)       # k-major, clip-minor
    v = np.zeros_like(clips)
    v[:, 1:] = clips[:, 1:] - clips[:, :-1]
    a = np.zeros_like(clips)
    if accel == "reference":
        a[:, 2:] = clips[:, 2:] - clips[:, 1:-1]     # the reference applies it to positions
    else:
        a[:, 2:] = v[:, 2:] - v[:, 1:-1]
    ch, cw = gh // 4, gw // 4
    return np.concatenate([histograms(v, ch, cw), histograms(a, ch, cw)], axis=1)


def frechet(f1, f2):
    mu1, mu2 = f1.mean(axis=0), f2.mean(axis=0)
    s1, s2 = np.cov(f1, rowvar=False), np.cov(f2, rowvar=False)
    eye = np.eye(s1.shape[0]) * EPS
    ev = np.linalg.eigvals((s1 + eye) @ (s2 + eye))
    tr_sqrt = np.sqrt(np.maximum(ev.real, 0.0)).sum()
    return float(((mu1 - mu2) ** 2).sum() + np.trace(s1) + np.trace(s2) - 2.0 * tr_sqrt)


def fvmd_metrics(gt, pred, accel):
    fg = [fvmd_features(gt[s], accel) for s in range(gt.shape[0])]
    fp = [fvmd_features(pred[s], accel) for s in range(pred.shape[0])]
    per_scene = [frechet(fp[s], fg[s]) for s in range(len(fg))]
    pooled = per_scene[0] if len(fg) == 1 else frechet(np.concatenate(fp), np.concatenate(fg))
    return {"fvmd": pooled, "fvmd_s": float(np.mean(per_scene))}


# ---------------------------------------------------------------- comparison
MSE_KEYS = ["best_of_k", "mse_min", "mse_mean", "mse_meant", "kappa", "kappa_gt", "lrtl",
            "energy_distance"]
FVMD_KEYS = ["fvmd", "fvmd_s"]


def run_case(name, tool, workdir, rng, scenes, k_gt, k_pred, frames, gh, gw, accel, obj_dtype,
             threads, clip=None):
    objects = make_objects(rng, scenes, gh, gw, obj_dtype if obj_dtype else np.int64)
    gt = make_tracks(rng, scenes, k_gt, frames, gh, gw, objects)
    pred = make_tracks(rng, scenes, k_pred, frames, gh, gw, objects)
    if clip is not None:
        # a few points thrown far outside the frame, then the out-of-frame convention
        gt[0, 0, -1, 0, 0] = (1e5, -3e4)
        pred[-1, -1, frames // 2, 1, 1] = (-2e5, 7e4)
    paths = {n: os.path.join(workdir, f"{name}_{n}.npy") for n in ("gt", "pred", "obj")}
    np.save(paths["gt"], gt)
    np.save(paths["pred"], pred)
    out = os.path.join(workdir, f"{name}.json")
    cmd = [tool, "score", "--gt", paths["gt"], "--pred", paths["pred"], "--json", out,
           "--fvmd-accel", accel, "--threads", str(threads)]
    if clip is not None:
        w, h, margin = clip
        cmd += ["--clip-frame", f"{w},{h}", "--clip-margin", str(margin)]
        lo, hi = np.array([-margin * w, -margin * h]), np.array([(1 + margin) * w, (1 + margin) * h])
        gt = np.clip(gt, lo.astype(np.float32), hi.astype(np.float32))
        pred = np.clip(pred, lo.astype(np.float32), hi.astype(np.float32))
    if obj_dtype is not None:
        np.save(paths["obj"], objects)
        cmd += ["--objects", paths["obj"]]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        print(f"[{name}] run-benchmark failed ({proc.returncode}): {proc.stderr.strip()}")
        return False
    with open(out) as f:
        got = json.load(f)

    want = mse_metrics(gt, pred)
    want["kappa"], want["kappa_gt"] = kappa(pred), kappa(gt)
    want["energy_distance"] = energy_distance(gt, pred)
    if obj_dtype is not None:
        want["lrtl"] = lrtl(pred, objects)
    want.update(fvmd_metrics(gt, pred, accel))

    ok = True
    if (obj_dtype is not None) != ("lrtl" in got):
        print(f"[{name}] lrtl key {'missing' if obj_dtype is not None else 'unexpected'}")
        ok = False
    for key in FVMD_KEYS + MSE_KEYS:
        if key not in want:
            continue
        tol = 1e-4 if key in FVMD_KEYS else 1e-6
        w, g = want[key], got.get(key)
        rel = abs(g - w) / max(abs(w), 1e-12) if g is not None else float("inf")
        status = "ok" if rel <= tol else "MISMATCH"
        ok &= rel <= tol
        print(f"[{name}] {key:10s} numpy {w:.12g}  run-benchmark {g:.12g}  rel {rel:.2e}  {status}")
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run-benchmark", required=True, help="path to the run-benchmark binary")
    parser.add_argument("--workdir", help="folder for the generated arrays (default: temporary)")
    parser.add_argument("--seed", type=int, default=20240611)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    with tempfile.TemporaryDirectory() as tmp:
        workdir = args.workdir or tmp
        os.makedirs(workdir, exist_ok=True)
        cases = [
            # name, S, Kg, Kp, T, Gy, Gx, accel, objects dtype, threads
            ("small_reference", 2, 3, 4, 19, 8, 8, "reference", np.uint8, 2),
            ("cropped_second_difference", 2, 4, 3, 17, 10, 9, "second-difference", np.int64, 1),
            ("large_set_reference", 1, 36, 40, 24, 8, 8, "reference", None, 2),
            ("large_set_second_difference", 1, 36, 40, 24, 8, 8, "second-difference", np.int32, 2),
            ("clipped_reference", 2, 5, 6, 18, 8, 8, "reference", np.uint8, 2, (256, 192, 1.0)),
        ]
        ok = True
        for case in cases:
            ok &= run_case(case[0], args.run_benchmark, workdir, rng, *case[1:])
    print("crosscheck: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
