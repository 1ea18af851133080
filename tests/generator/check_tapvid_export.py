#!/usr/bin/env python3
"""`generate-dataset export-tapvid` read back with numpy.load: a tiny dataset kept with
--frames all is exported with --points all, moving and 7, and every file is compared with the
dataset itself: the video with the frame PNGs (decoded here with zlib), query_points (t, y, x)
with the frame-0 grid, target_points with tracks.npy, occluded with visible.npy; the moving
subset with the points that leave a 1 px disc; the sample of 7 drawn alike on a second export.
Exit status: 0 pass, 1 mismatch, 77 skipped (NumPy missing; CTest SKIP_RETURN_CODE).
"""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

try:
    import numpy as np
except ImportError:  # pragma: no cover - environment without numpy
    print("check_tapvid_export.py: numpy is not available, skipping")
    sys.exit(77)


def read_png_rgb(path):
    """An 8-bit RGB, non-interlaced PNG as uint8 [H, W, 3] (filters 0-4)."""
    data = open(path, "rb").read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 2, path
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * 3
    out = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        for x in range(stride):
            a = cur[x - 3] if x >= 3 else 0
            b = prev[x]
            c = prev[x - 3] if x >= 3 else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 255
        out[y] = cur
        prev = cur
    return out.reshape(height, width, 3).astype(np.uint8)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--generate-dataset", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.workdir, ignore_errors=True)
    root = os.path.join(args.workdir, "data")
    tool = args.generate_dataset
    subprocess.run([tool, "--out", root, "--split", "eval-id", "--scenes", "2", "--futures", "2",
                    "--frames", "all", "--resolution", "64", "--grid", "8",
                    "--frames-per-future", "6", "--seed", "4", "--threads", "2"], check=True)
    for points in ("all", "moving", "7"):
        subprocess.run([tool, "export-tapvid", root, "--split", "eval-id", "--points", points,
                        "--out", os.path.join(args.workdir, points)], check=True)
    subprocess.run([tool, "export-tapvid", root, "--split", "eval-id", "--points", "7", "--out",
                    os.path.join(args.workdir, "7again")], check=True)

    manifest = json.load(open(os.path.join(root, "dataset.json")))
    ok = True
    for scene in manifest["splits"]["eval-id"]["scenes"]:
        d = os.path.join(root, "eval-id", scene["id"])
        tracks = np.load(os.path.join(d, "tracks.npy"))
        visible = np.load(os.path.join(d, "visible.npy"))
        for f in range(tracks.shape[0]):
            t, g = tracks.shape[1], tracks.shape[2]
            xy = tracks[f].reshape(t, g * g, 2).transpose(1, 0, 2)          # [P, T, 2]
            occ = (visible[f].reshape(t, g * g) == 0).T                     # [P, T]
            disp = xy * (256.0 / 64.0) - xy[:, :1] * (256.0 / 64.0)
            moving = ((disp ** 2).sum(-1) > 1.0).any(axis=1)
            frames = np.stack([read_png_rgb(os.path.join(d, "frames", f"f{f:03d}",
                                                         f"rgb_{k:05d}.png")) for k in range(t)])
            for points in ("all", "moving", "7"):
                npz = np.load(os.path.join(args.workdir, points, "eval-id", scene["id"],
                                           f"f{f:03d}.npz"))
                if sorted(npz.files) != ["occluded", "query_points", "target_points", "video"]:
                    print("keys", npz.files)
                    ok = False
                q, tp, oc, v = (npz["query_points"], npz["target_points"], npz["occluded"],
                                npz["video"])
                sel = {"all": np.arange(g * g), "moving": np.flatnonzero(moving)}.get(points)
                if sel is None:  # the sample: grid order, 7 distinct points, reproducible
                    sel = np.flatnonzero(np.isin(np.arange(g * g), [
                        int(round(y / 8 - 0.5)) * g + int(round(x / 8 - 0.5))
                        for _, y, x in q]))
                    again = np.load(os.path.join(args.workdir, "7again", "eval-id", scene["id"],
                                                 f"f{f:03d}.npz"))["query_points"]
                    ok &= len(sel) == 7 and np.array_equal(again, q)
                checks = {
                    "dtypes": (v.dtype == np.uint8 and q.dtype == np.float32 and
                               tp.dtype == np.float32 and oc.dtype == np.bool_),
                    "video": np.array_equal(v, frames),
                    "query": np.array_equal(q, np.stack([np.zeros(len(sel)), xy[sel, 0, 1],
                                                         xy[sel, 0, 0]], 1).astype(np.float32)),
                    "target": np.array_equal(tp, xy[sel]),
                    "occluded": np.array_equal(oc, occ[sel]),
                }
                bad = [k for k, good in checks.items() if not good]
                print(f"{scene['id']}/f{f:03d} --points {points}: {len(sel)} points, "
                      f"{'ok' if not bad else 'MISMATCH ' + ','.join(bad)}")
                ok &= not bad
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
