"""Shared fixtures of the Python package's tests: the tools of the build, and a tiny dataset
generated once per test file by generate-dataset."""
import os
import subprocess
from pathlib import Path

import pytest

BIN = Path(os.environ.get("FT_BIN_DIR", "build/bin"))
SOURCE = Path(os.environ.get("FT_SOURCE_DIR", Path(__file__).resolve().parents[2]))

# the tiny dataset's flags: every test that regenerates a scene uses the same ones
TINY = dict(seed=7, resolution=64, grid=8, frames_per_future=16)


def tool(name: str, *args, check: bool = True) -> subprocess.CompletedProcess:
    """Runs build/bin/<name> with `args`; fails the test on a non-zero exit when `check`."""
    r = subprocess.run([str(BIN / name), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"{name} {' '.join(map(str, args))} failed ({r.returncode}):\n"
                             f"{r.stdout}\n{r.stderr}")
    return r


def generate(root: Path, split: str, scenes: int, futures: int, frames: str) -> Path:
    """generate-dataset with the TINY flags into `root`."""
    tool("generate-dataset", "--out", root, "--split", split, "--scenes", scenes, "--futures",
         futures, "--frames", frames, "--seed", TINY["seed"], "--resolution", TINY["resolution"],
         "--grid", TINY["grid"], "--frames-per-future", TINY["frames_per_future"],
         "--threads", 2)
    return root


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory) -> Path:
    """A dataset with split "train" (3 scenes, 1 future, frames first) and "eval-id" (2 scenes,
    3 futures, frames all)."""
    root = tmp_path_factory.mktemp("data")
    generate(root, "train", 3, 1, "first")
    generate(root, "eval-id", 2, 3, "all")
    return root
