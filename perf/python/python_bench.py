"""Speed of the Python package against the command-line tools, side by side in one run.

    PYTHONPATH=build/python python3 perf/python/python_bench.py [--repeats 3] [--scenes 16]

1. generate: tracks-only scenes per second on one core: futuretracks.generate_scene(...,
   frames="none") in this process, one thread, against `generate-dataset --frames none
   --threads 1` on the same scenes, per CPU second (one core's work: both run on one thread)
   and per wall second; the command also once started, (N - 1) / (cpu(N) - cpu(1)), without
   process start, OSMesa context and manifest. The ratio python / CLI per core once started is
   the figure (the target is >= 0.8); CPU time keeps it steady when other jobs share the cores.
2. score: the metric suite on a split of the paper's size (16 scenes, 64 predicted and 64 true
   futures, 32 x 32 grid, T = 24, objects included): futuretracks.score() on the arrays in
   memory, against `run-benchmark score` on the same arrays as .npy files (reading them
   included), wall and CPU time; ratio python / CLI in wall time (the target is <= 1.05).
   Also score() with the arrays loaded by np.load inside the timing, the command's work.
Medians over --repeats runs, the two sides alternating.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import futuretracks as ft

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("FT_BIN_DIR", ROOT / "build" / "bin"))


def timed(fn):
    """(wall seconds, CPU seconds of this process and of the children it waited for) of fn()."""
    def cpu():
        me, kids = (resource.getrusage(w) for w in (resource.RUSAGE_SELF,
                                                    resource.RUSAGE_CHILDREN))
        return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime
    w0, c0 = time.perf_counter(), cpu()
    fn()
    return time.perf_counter() - w0, cpu() - c0


def medians(runs):
    return tuple(statistics.median(r[i] for r in runs) for i in range(2))


def bench_generate(scenes, repeats, tmp):
    def python():
        for i in range(scenes):
            ft.generate_scene(0, i, frames="none")

    def cli(n):
        out = tmp / "gen"
        t = timed(lambda: subprocess.run(
            [BIN / "generate-dataset", "--out", out, "--split", "train", "--scenes", str(n),
             "--frames", "none", "--threads", "1"],
            check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        subprocess.run(["rm", "-rf", out], check=True)
        return t

    ft.generate_scene(0, 0, frames="none")  # this thread's engine and OSMesa context
    py, sh, one = [], [], []
    for _ in range(repeats):
        py.append(timed(python))
        sh.append(cli(scenes))
        one.append(cli(1))
    (py_wall, py_cpu), (sh_wall, sh_cpu), (one_wall, one_cpu) = map(medians, (py, sh, one))
    print(f"generate, tracks only: movi-a, 256 x 256, grid 32, T = 24, 1 future, scenes "
          f"0..{scenes - 1}, one thread (medians of {repeats}):")
    print("                                      scenes/s wall   scenes/s per CPU second")
    print(f"  python generate_scene              {scenes / py_wall:10.2f}   {scenes / py_cpu:10.2f}")
    print(f"  generate-dataset --frames none     {scenes / sh_wall:10.2f}   {scenes / sh_cpu:10.2f}")
    # the command's cost per scene without its fixed start-up (process, OSMesa context,
    # manifest): what its scenes cost once the run is under way
    marginal = (scenes - 1) / (sh_cpu - one_cpu)
    print(f"  generate-dataset, once started     {'':10}   {marginal:10.2f}   "
          f"(({scenes} - 1) / (cpu({scenes}) - cpu(1)))")
    print(f"  ratio python / CLI per core, once started  {scenes / py_cpu / marginal:6.3f}  "
          f"(target >= 0.8); whole runs, per CPU second {sh_cpu / py_cpu:.3f}, wall "
          f"{sh_wall / py_wall:.3f}")


def paper_split(seed=0):
    # random walks from the query grid: float32 [16, 64, 24, 32, 32, 2], and object ids
    rng = np.random.default_rng(seed)
    grid = (np.stack(np.meshgrid(np.arange(32), np.arange(32)), -1) + 0.5) * 8.0
    def walks():
        steps = rng.normal(0, 1.5, size=(16, 64, 24, 32, 32, 2)).astype(np.float32)
        steps[:, :, 0] = 0
        return (np.cumsum(steps, axis=2) + grid).astype(np.float32)
    objects = rng.integers(0, 6, size=(16, 32, 32)).astype(np.uint8)
    return walks(), walks(), objects


def bench_score(repeats, tmp):
    gt, pred, objects = paper_split()
    for name, a in (("gt", gt), ("pred", pred), ("obj", objects)):
        np.save(tmp / f"{name}.npy", a)
    files = [tmp / "gt.npy", tmp / "pred.npy", tmp / "obj.npy"]

    def cli():
        subprocess.run([BIN / "run-benchmark", "score", "--gt", files[0], "--pred", files[1],
                        "--objects", files[2], "--json", tmp / "score.json"], check=True,
                       stdout=subprocess.DEVNULL)

    def loaded():
        ft.score(*(np.load(f) for f in files))

    py, sh, py_load = [], [], []
    for _ in range(repeats):
        py.append(timed(lambda: ft.score(gt, pred, objects)))
        sh.append(timed(cli))
        py_load.append(timed(loaded))
    (a, a_cpu), (b, b_cpu), (c, c_cpu) = map(medians, (py, sh, py_load))
    print("score, paper-size split (16 scenes x 64 x 64 samples, 32 x 32, T = 24, objects), "
          f"all cores (medians of {repeats}):")
    print("                                     wall s    CPU s")
    print(f"  python score(), arrays in memory  {a:7.3f}  {a_cpu:7.3f}")
    print(f"  python np.load + score()          {c:7.3f}  {c_cpu:7.3f}")
    print(f"  run-benchmark score               {b:7.3f}  {b_cpu:7.3f}")
    print(f"  ratio python / CLI, wall {a / b:.3f} (target <= 1.05), CPU {a_cpu / b_cpu:.3f}; "
          f"with np.load, wall {c / b:.3f}, CPU {c_cpu / b_cpu:.3f}")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--scenes", type=int, default=16, help="scenes per generate run")
    p.add_argument("--only", choices=["generate", "score"])
    args = p.parse_args()
    print(f"futuretracks {ft.__version__}, {os.cpu_count()} cores, python {sys.version.split()[0]}")
    with tempfile.TemporaryDirectory() as d:
        if args.only in (None, "generate"):
            bench_generate(args.scenes, args.repeats, Path(d))
        if args.only in (None, "score"):
            bench_score(args.repeats, Path(d))


if __name__ == "__main__":
    main()
