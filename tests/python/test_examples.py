"""The examples in examples/ run, with tiny settings."""
import os
import subprocess
import sys

import pytest

from conftest import BIN, SOURCE


def run(script, *args):
    env = dict(os.environ, FT_BIN_DIR=str(BIN))
    r = subprocess.run([sys.executable, str(SOURCE / "examples" / script), *map(str, args)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_score_predictions(tiny_dataset, tmp_path):
    out = run("score_predictions.py", "--data", tiny_dataset, "--split", "eval-id",
              "--preds", tmp_path / "preds", "--out", tmp_path / "report")
    assert "python" in out and "run-benchmark" in out and "fvmd" in out
    assert "identical: yes" in out  # the same numbers both ways


def test_train_regression_torch():
    pytest.importorskip("torch")
    out = run("train_regression_torch.py", "--scenes", 4, "--steps", 3, "--resolution", 64,
              "--grid", 8, "--frames", 16)
    assert "step 3" in out
