"""futuretracks.write_predictions(): files run-benchmark's external method reads."""
import json
import os

import numpy as np
import pytest

import futuretracks as ft
from conftest import tool


def test_run_benchmark_scores_written_predictions(tiny_dataset, tmp_path):
    # the true futures as predictions: best_of_k 0, as docs/benchmark.md says of `external`
    split = ft.open_dataset(tiny_dataset).split("eval-id")
    preds = tmp_path / "preds"
    for scene in split:
        path = ft.write_predictions(preds, "eval-id", scene.id, np.asarray(scene.tracks))
        assert path == str(preds / "eval-id" / scene.id / "tracks.npy")
        assert np.array_equal(np.load(path), scene.tracks)
    ft.write_predictions(preds, "eval-id", 1, np.asarray(split[1].tracks))  # an index works too
    tool("run-benchmark", "--data", tiny_dataset, "--splits", "eval-id", "--samples", 3,
         "--methods", f"external:mine={preds}", "--out", tmp_path / "report", "--threads", 2)
    board = json.loads((tmp_path / "report" / "leaderboard.json").read_text())
    text = json.dumps(board)
    assert "external:mine" in text and '"best_of_k": 0.0' in text


def test_bad_predictions_raise_naming_the_file(tmp_path):
    good = np.zeros((2, 16, 4, 4, 2), np.float32)
    nan = good.copy()
    nan[1, 3, 2, 1, 0] = np.nan
    target = str(tmp_path / "p" / "eval-id" / "00000" / "tracks.npy")
    for tracks, match in [(good.astype(np.float64), "got float64"), (good[0], "got float32"),
                          (nan, r"non-finite value nan at \[1, 3, 2, 1, 0\]")]:
        with pytest.raises(ValueError) as e:
            ft.write_predictions(tmp_path / "p", "eval-id", "00000", tracks)
        assert target in str(e.value) and __import__("re").search(match, str(e.value))
        assert not os.path.exists(target)
    for split, scene, match in [("../x", "00000", "outside the predictions folder"),
                                ("eval-id", "3", "scene_id"), ("eval-id", "../../x", "scene_id")]:
        with pytest.raises(ValueError, match=match):
            ft.write_predictions(tmp_path / "p", split, scene, good)
    # a symlinked folder leading out of the predictions folder
    (tmp_path / "outside").mkdir()
    (tmp_path / "p").mkdir(exist_ok=True)
    os.symlink(tmp_path / "outside", tmp_path / "p" / "eval-ood")
    with pytest.raises(ValueError, match="outside the predictions folder.*through the symlink"):
        ft.write_predictions(tmp_path / "p", "eval-ood", "00000", good)
    assert not list((tmp_path / "outside").iterdir())
