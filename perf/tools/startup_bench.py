#!/usr/bin/env python3
"""Start-up time of the tools: commands that do (almost) no work, so that what they measure is
loading and initialising the programs and the shared libraries they link.

    python3 perf/tools/startup_bench.py BIN_DIR [--reps N] [--base BASE_BIN_DIR]

BIN_DIR holds run-benchmark and generate-dataset (and train-forecaster). With --base (another
build's bin/), both builds run each command alternately, rep after rep, and the ratio base / new
is printed. Prints the median wall time and the median CPU time (user + system) of each command,
in milliseconds. `import futuretracks` runs with /usr/bin/python3 and PYTHONPATH=<bin>/../python
when that folder exists. `score` scores a small case (2 scenes, 3 true and 4
predicted futures, 8 x 8 grid, T = 17, objects; the shape of the score tests' arrays),
whose own work is a few milliseconds.
"""
import argparse
import os
import random
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PYTHON = "/usr/bin/python3"


def commands(bin_dir, work):
    """(label, argv, env) of each command, for the build in bin_dir."""
    b = Path(bin_dir)
    out = [
        ("run-benchmark --version", [b / "run-benchmark", "--version"], None),
        ("run-benchmark --help", [b / "run-benchmark", "--help"], None),
        ("run-benchmark --list", [b / "run-benchmark", "--list"], None),
        ("run-benchmark score (small case)",
         [b / "run-benchmark", "score", "--gt", work / "gt.npy", "--pred", work / "pred.npy",
          "--objects", work / "obj.npy", "--json", work / "out.json", "--threads", "1"], None),
        ("generate-dataset --version", [b / "generate-dataset", "--version"], None),
        ("generate-dataset --help", [b / "generate-dataset", "--help"], None),
        ("train-forecaster --version", [b / "train-forecaster", "--version"], None),
    ]
    py = b.parent / "python"
    if (py / "futuretracks").is_dir():
        env = dict(os.environ, PYTHONPATH=str(py))
        out.append(("python3 -c 'import futuretracks'", [PYTHON, "-c", "import futuretracks"],
                    env))
    return [c for c in out if c[0].startswith("python3") or Path(c[1][0]).exists()]


def run_once(argv, env):
    """(wall ms, CPU ms) of one run; the command must succeed."""
    start = time.perf_counter()
    p = subprocess.Popen([str(a) for a in argv], env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = (time.perf_counter() - start) * 1e3
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(map(str, argv))}\n{p.stderr.read().decode()}")
    return wall, (usage.ru_utime + usage.ru_stime) * 1e3


def save_npy(path, descr, shape, values):
    """A version 1.0 .npy file of little-endian values."""
    header = f"{{'descr': '{descr}', 'fortran_order': False, 'shape': {tuple(shape)}, }}"
    header += " " * (63 - (10 + len(header)) % 64) + "\n"
    code = {"<f4": "f", "|u1": "B"}[descr]
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
        f.write(struct.pack(f"<{len(values)}{code}", *values))


def make_score_case(work):
    r = random.Random(1)
    for name, k in (("gt", 3), ("pred", 4)):
        shape = (2, k, 17, 8, 8, 2)
        n = 2 * k * 17 * 8 * 8 * 2
        save_npy(work / f"{name}.npy", "<f4", shape, [r.uniform(0, 256) for _ in range(n)])
    save_npy(work / "obj.npy", "|u1", (2, 8, 8), [r.randrange(4) for _ in range(128)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bin_dir")
    ap.add_argument("--reps", type=int, default=11)
    ap.add_argument("--base", help="another build's bin/ folder, run alternately")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as d:
        work = Path(d)
        make_score_case(work)
        builds = [("new", args.bin_dir)] + ([("base", args.base)] if args.base else [])
        cmds = {name: {c[0]: c for c in commands(path, work)} for name, path in builds}
        labels = [l for l in cmds["new"] if all(l in cmds[n] for n, _ in builds)]
        print(f"start-up: medians of {args.reps} runs in ms (wall / CPU user+system), "
              f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the start")
        head = f"{'command':36s}"
        for name, _ in reversed(builds):
            head += f" {name + ' wall':>10s} {name + ' cpu':>9s}"
        print(head + ("   base/new wall" if args.base else ""))
        for label in labels:
            times = {name: [] for name, _ in builds}
            for _ in range(args.reps):
                for name, _ in reversed(builds):
                    _, argv, env = cmds[name][label]
                    times[name].append(run_once(argv, env))
            line = f"{label:36s}"
            med = {}
            for name, _ in reversed(builds):
                wall = statistics.median(t[0] for t in times[name])
                cpu = statistics.median(t[1] for t in times[name])
                med[name] = wall
                line += f" {wall:10.1f} {cpu:9.1f}"
            if args.base:
                line += f"   {med['base'] / med['new']:6.1f}x"
            print(line, flush=True)
        print(f"load average {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
