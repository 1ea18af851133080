"""futuretracks.score() against `run-benchmark score --json` on the same arrays."""
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import futuretracks as ft
from conftest import tool

METRICS = ["fvmd", "fvmd_s", "best_of_k", "mse_min", "mse_mean", "mse_meant", "lrtl", "kappa",
           "kappa_gt", "energy_distance"]


def test_metric_columns_are_the_report_keys_in_order():
    assert [c["key"] for c in ft.metric_columns()] == METRICS
    by_key = {c["key"]: c for c in ft.metric_columns()}
    assert by_key["kappa"]["better"] == "match kappa_gt"
    assert not by_key["fvmd"]["interval"] and by_key["fvmd_s"]["interval"]
    assert not by_key["kappa_gt"]["table"]


def tracks(rng, s, k, t, g, spread):
    """Random walks starting on a grid: float32 [S, K, T, G, G, 2]."""
    start = (np.stack(np.meshgrid(np.arange(g), np.arange(g)), -1) + 0.5) * 8.0
    steps = rng.normal(0.0, spread, size=(s, k, t, g, g, 2)).cumsum(axis=2)
    steps[:, :, 0] = 0
    return (start + steps).astype(np.float32)


def array_sets():
    rng = np.random.default_rng(3)
    gt = tracks(rng, 2, 4, 16, 4, 1.0)
    yield "small", gt, tracks(rng, 2, 3, 16, 4, 1.5), None
    gt = tracks(rng, 3, 5, 20, 6, 0.7)
    obj = rng.integers(0, 3, size=(3, 6, 6)).astype(np.uint8)
    yield "objects-uint8", gt, tracks(rng, 3, 6, 20, 6, 0.9), obj
    gt = tracks(rng, 1, 2, 24, 8, 2.0)
    obj = rng.integers(0, 2, size=(1, 8, 8)).astype(np.int64)
    yield "objects-int64", gt, gt.copy(), obj
    gt = tracks(rng, 2, 1, 17, 4, 1.0)
    yield "one-sample", gt, tracks(rng, 2, 2, 17, 4, 3.0), np.zeros((2, 4, 4), np.int32)


def cli_score(tmp_path, gt, pred, obj, accel):
    paths = {"gt": tmp_path / "gt.npy", "pred": tmp_path / "pred.npy"}
    np.save(paths["gt"], gt)
    np.save(paths["pred"], pred)
    args = ["score", "--gt", paths["gt"], "--pred", paths["pred"], "--fvmd-accel", accel,
            "--json", tmp_path / "out.json"]
    if obj is not None:
        paths["objects"] = tmp_path / "obj.npy"
        np.save(paths["objects"], obj)
        args += ["--objects", paths["objects"]]
    tool("run-benchmark", *args)
    return json.loads((tmp_path / "out.json").read_text()), paths


@pytest.mark.parametrize("accel", ["reference", "second-difference"])
def test_score_equals_cli_json(tmp_path, accel):
    for name, gt, pred, obj in array_sets():
        cli, paths = cli_score(tmp_path, gt, pred, obj, accel)
        got = ft.score(gt, pred, obj, fvmd_accel=accel, threads=2)
        assert list(got) == list(cli), name
        for key in METRICS:
            if key in cli:
                # bit for bit: the same float64 (None for a NaN lrtl)
                assert got[key] == cli[key], (name, key, got[key], cli[key])
        assert got["config"]["gt"] is None and got["config"]["pred"] is None
        # by path: the whole report, config included, is the command's
        by_path = ft.score(str(paths["gt"]), paths["pred"], paths.get("objects"),
                           fvmd_accel=accel, threads=0)
        cli["config"]["threads"] = 0
        assert by_path == cli, name


def test_clip_frame_equals_the_cli(tmp_path):
    rng = np.random.default_rng(5)
    gt, pred = tracks(rng, 2, 4, 17, 4, 2.0), tracks(rng, 2, 5, 17, 4, 2.0)
    pred[1, 2, 9, 0, 0] = (3e5, -1e5)  # one point far outside the frame
    np.save(tmp_path / "gt.npy", gt)
    np.save(tmp_path / "pred.npy", pred)
    tool("run-benchmark", "score", "--gt", tmp_path / "gt.npy", "--pred", tmp_path / "pred.npy",
         "--clip-frame", "256,256", "--clip-margin", "0.5", "--json", tmp_path / "out.json")
    cli = json.loads((tmp_path / "out.json").read_text())
    got = ft.score(gt, pred, clip_frame=(256, 256), clip_margin=0.5)
    for key in METRICS:
        assert got.get(key) == cli.get(key), key
    assert got["config"]["clip"] == {"frame": [256, 256], "margin": 0.5}
    assert ft.score(gt, pred)["kappa"] > 100 * got["kappa"]


def test_threads_and_layout_do_not_change_the_result():
    rng = np.random.default_rng(5)
    gt, pred = tracks(rng, 2, 4, 16, 4, 1.0), tracks(rng, 2, 4, 16, 4, 1.0)
    ref = ft.score(gt, pred, threads=1)
    for kwargs in ({"threads": 2}, {"threads": 0}):
        assert ft.score(gt, pred, **kwargs) == {**ref, "config": {**ref["config"], **kwargs}}
    # a Fortran-order or big-endian float32 array is the same values: copied, same result
    assert ft.score(np.asfortranarray(gt), pred, threads=1) == ref
    assert ft.score(gt.astype(">f4"), pred, threads=1) == ref


def cli_error(tmp_path, gt, pred, obj=None, accel="reference", threads=0):
    """run-benchmark score's message for these arrays (without the tool's name)."""
    np.save(tmp_path / "g.npy", gt)
    np.save(tmp_path / "p.npy", pred)
    args = ["score", "--gt", tmp_path / "g.npy", "--pred", tmp_path / "p.npy", "--fvmd-accel",
            accel, "--threads", threads, "--json", tmp_path / "e.json"]
    if obj is not None:
        np.save(tmp_path / "o.npy", obj)
        args += ["--objects", tmp_path / "o.npy"]
    r = tool("run-benchmark", *args, check=False)
    assert r.returncode == 2 and not (tmp_path / "e.json").exists()
    prefix = "run-benchmark: "
    assert r.stderr.startswith(prefix)
    return r.stderr[len(prefix):].strip()


def bad_inputs():
    rng = np.random.default_rng(9)
    good = tracks(rng, 2, 3, 16, 4, 1.0)
    nan = good.copy()
    nan[1, 2, 5, 3, 0, 1] = np.nan
    yield "float64", good.astype(np.float64), good, None, {}
    yield "rank", good[0], good, None, {}
    yield "short", good[:, :, :15], good[:, :, :15], None, {}
    yield "small-grid", good[:, :, :, :3], good[:, :, :, :3], None, {}
    yield "one-clip", good[:, :1], good, None, {}
    yield "non-finite", good, nan, None, {}
    yield "mismatch", good, good[:1], None, {}
    yield "objects-shape", good, good, np.zeros((2, 4, 5), np.uint8), {}
    yield "objects-dtype", good, good, np.zeros((2, 4, 4), np.float32), {}
    yield "objects-negative", good, good, -np.ones((2, 4, 4), np.int32), {}
    yield "accel", good, good, None, {"fvmd_accel": "fast"}
    yield "threads", good, good, None, {"threads": -1}


@pytest.mark.parametrize("case", list(bad_inputs()), ids=lambda c: c[0])
def test_bad_input_raises_the_cli_message(tmp_path, case):
    name, gt, pred, obj, kwargs = case
    message = cli_error(tmp_path, gt, pred, obj, kwargs.get("fvmd_accel", "reference"),
                        kwargs.get("threads", 0))
    # by path: the command's message exactly
    with pytest.raises(ValueError) as e:
        ft.score(tmp_path / "g.npy", tmp_path / "p.npy",
                 None if obj is None else tmp_path / "o.npy", **kwargs)
    assert str(e.value) == message
    # as arrays: the same message, each array named by its argument
    with pytest.raises(ValueError) as e:
        ft.score(gt, pred, obj, **kwargs)
    expected = (message.replace(f"'{tmp_path / 'g.npy'}' (--gt)", "gt")
                .replace(f"'{tmp_path / 'p.npy'}' (--pred)", "pred")
                .replace(f"'{tmp_path / 'o.npy'}' (--objects)", "objects"))
    assert str(e.value) == expected


def test_missing_file_names_it(tmp_path):
    with pytest.raises(OSError, match="absent.npy"):
        ft.score(tmp_path / "absent.npy", tmp_path / "absent.npy")


ZERO_COPY = r"""
import resource
import numpy as np
import futuretracks as ft

def peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # MiB

shape = (1, 16, 16, 128, 128, 2)  # 32 MiB per array, little working memory for the metrics
gt = np.empty(shape, np.float32)
gt[...] = np.arange(128, dtype=np.float32)[:, None, None]  # filled in place: no temporaries
pred = np.empty_like(gt)
np.add(gt, np.float32(1.0), out=pred)
before = peak()
ft.score(gt, pred, threads=1)
contiguous = peak() - before
fortran = np.empty(shape, np.float32, order="F")  # the same values in another layout
fortran[...] = gt
before = peak()
ft.score(fortran, pred, threads=1)
print(contiguous, peak() - before, gt.nbytes / 2**20)
"""


def test_large_inputs_are_not_copied():
    # peak resident memory while scoring: a C-contiguous float32 input adds far less than its
    # size; a Fortran-order one, which must be copied, adds about its size (the measure works)
    out = subprocess.run([sys.executable, "-c", ZERO_COPY], capture_output=True, text=True,
                         env=os.environ, check=True).stdout.split()
    contiguous, fortran, size = map(float, out)
    assert contiguous < 0.3 * size, (contiguous, size)
    assert fortran > 0.8 * size, (fortran, size)


def ticks_while(fn):
    """How often this thread ran while `fn` ran on another: many ticks only if fn lets go of
    the GIL."""
    t = threading.Thread(target=fn)
    ticks = 0
    t.start()
    while t.is_alive():
        ticks += 1
        time.sleep(0.001)
    t.join()
    return ticks


def test_the_gil_is_released_while_scoring():
    rng = np.random.default_rng(2)
    gt = tracks(rng, 4, 16, 24, 16, 1.0)
    assert ticks_while(lambda: ft.score(gt, gt, threads=1)) > 20
