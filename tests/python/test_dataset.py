"""futuretracks.open_dataset() against np.load / PIL / json.load of every file."""
import json
import shutil

import numpy as np
import pytest
from PIL import Image

import futuretracks as ft


def png(path):
    return np.asarray(Image.open(path))


def test_every_file_matches(tiny_dataset):
    d = ft.open_dataset(tiny_dataset)
    manifest = json.loads((tiny_dataset / "dataset.json").read_text())
    assert d.splits == sorted(manifest["splits"])
    checked = 0
    for name in d.splits:
        split = d.split(name)
        entries = manifest["splits"][name]["scenes"]
        assert len(split) == len(entries) and split.ids == [e["id"] for e in entries]
        for scene, entry in zip(split, entries):
            folder = tiny_dataset / name / entry["id"]
            assert scene.id == entry["id"] and scene.index == entry["index"]
            assert scene.spec == json.loads((folder / "scene.json").read_text())
            for attr in ("tracks", "visible", "query_objects", "poses"):
                array, want = getattr(scene, attr), np.load(folder / f"{attr}.npy")
                assert isinstance(array, np.memmap), attr  # mapped, not read
                assert array.dtype == want.dtype and np.array_equal(array, want), attr
                assert not array.flags.writeable
            assert np.array_equal(scene.image, png(folder / "image.png"))
            assert np.array_equal(scene.mask, png(folder / "mask.png"))
            rgb, mask = scene.frame(0, 0)
            assert np.array_equal(rgb, scene.image) and np.array_equal(mask, scene.mask)
            for f in range(split.futures):
                for t in range(split.frames):
                    rgb_path = folder / "frames" / f"f{f:03d}" / f"rgb_{t:05d}.png"
                    if not rgb_path.exists():
                        continue
                    rgb, mask = scene.frame(f, t)
                    assert np.array_equal(rgb, png(rgb_path))
                    assert np.array_equal(mask, png(rgb_path.with_name(f"mask_{t:05d}.png")))
                    checked += 1
            listed = set(entry["files"])
            assert listed >= {"scene.json", "image.png", "mask.png", "tracks.npy"}
    assert checked == 2 * 3 * 16  # every frame of eval-id


def test_missing_frames_and_out_of_range(tiny_dataset):
    scene = ft.open_dataset(tiny_dataset).split("train")[0]
    with pytest.raises(ValueError, match=r"rgb_00003.png.*keeps frames 'first'"):
        scene.frame(0, 3)
    with pytest.raises(IndexError):
        scene.frame(1, 0)
    with pytest.raises(IndexError):
        ft.open_dataset(tiny_dataset).split("train")[3]


@pytest.fixture
def copy(tiny_dataset, tmp_path):
    root = tmp_path / "copy"
    shutil.copytree(tiny_dataset, root)
    return root


def scene_dir(root):
    return root / "train" / "00001"


def test_bad_manifest(copy, tmp_path):
    with pytest.raises((ValueError, OSError), match=str(tmp_path / "nothing")):
        ft.open_dataset(tmp_path / "nothing")
    (copy / "dataset.json").write_text("{not json")
    with pytest.raises(ValueError, match="dataset.json"):
        ft.open_dataset(copy)


def test_unknown_split_names_the_ones_there_are(copy):
    with pytest.raises(ValueError, match="eval-id.*train|train.*eval-id"):
        ft.open_dataset(copy).split("eval-ood")


@pytest.mark.parametrize("change, attr, match", [
    (lambda d: np.save(d / "tracks.npy", np.load(d / "tracks.npy").astype(np.float64)),
     "tracks", r"tracks.npy': expected float32 \[1, 16, 8, 8, 2\].*got float64"),
    (lambda d: np.save(d / "visible.npy", np.load(d / "visible.npy")[:, :3]),
     "visible", r"visible.npy': expected uint8 \[1, 16, 8, 8\].*got uint8 \[1, 3, 8, 8\]"),
    (lambda d: np.save(d / "query_objects.npy", np.zeros((8, 8), np.int32)),
     "query_objects", r"query_objects.npy': expected uint8 \[8, 8\]"),
    (lambda d: np.save(d / "poses.npy", np.load(d / "poses.npy")[:, :, :1]),
     "poses", r"poses.npy': expected float32 \[1, 16, \d+, 7\]"),
    (lambda d: np.save(d / "tracks.npy", np.full((1, 16, 8, 8, 2), np.inf, np.float32)),
     "tracks", r"tracks.npy': non-finite value at flat index 0"),
    (lambda d: (d / "tracks.npy").write_bytes(b"\x93NUMPY garbage"),
     "tracks", r"tracks.npy': not a readable .npy file"),
    (lambda d: (d / "poses.npy").unlink(), "poses", r"poses.npy"),
    (lambda d: (d / "image.png").write_bytes(b"not a png"), "image", r"image.png"),
    (lambda d: shutil.copy(d / "mask.png", d / "image.png"), "image",
     r"image.png': expected an RGB image of 64 x 64 px"),
    (lambda d: (d / "scene.json").write_text("[1"), "spec", r"scene.json' is not valid JSON"),
    (lambda d: shutil.rmtree(d), "tracks", r"00001' is listed in dataset.json but missing"),
], ids=["dtype", "shape", "objects-dtype", "objects-count", "non-finite", "corrupt", "missing",
        "png", "png-channels", "json", "folder"])
def test_bad_scene_file_names_it(copy, change, attr, match):
    change(scene_dir(copy))
    scene = ft.open_dataset(copy).split("train")[1]
    with pytest.raises((ValueError, OSError), match=match):
        getattr(scene, attr)
