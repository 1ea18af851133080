"""futuretracks.generate_scene() against the files generate-dataset writes."""
import json
import threading

import numpy as np
from PIL import Image

import futuretracks as ft
from conftest import TINY


def assert_scene_equals_files(a, folder, futures, all_frames):
    for name in ("tracks", "visible", "query_objects", "poses"):
        want = np.load(folder / f"{name}.npy")
        assert a[name].dtype == want.dtype and a[name].shape == want.shape, name
        assert a[name].tobytes() == want.tobytes(), name
    assert a["image"].tobytes() == np.asarray(Image.open(folder / "image.png")).tobytes()
    assert a["mask"].tobytes() == np.asarray(Image.open(folder / "mask.png")).tobytes()
    assert a["spec"] == json.loads((folder / "scene.json").read_text())
    assert ("frames" in a) == all_frames
    if all_frames:
        for f in range(futures):
            for t in range(TINY["frames_per_future"]):
                d = folder / "frames" / f"f{f:03d}"
                assert np.array_equal(a["frames"][f, t], np.asarray(Image.open(d / f"rgb_{t:05d}.png")))
                assert np.array_equal(a["frame_masks"][f, t],
                                      np.asarray(Image.open(d / f"mask_{t:05d}.png")))


def make(index, split, futures, frames):
    return ft.generate_scene(TINY["seed"], index, split=split, futures=futures, frames=frames,
                             resolution=TINY["resolution"], grid=TINY["grid"],
                             frames_per_future=TINY["frames_per_future"])


def test_equals_generate_dataset(tiny_dataset):
    for index in range(3):
        assert_scene_equals_files(make(index, "train", 1, "first"),
                                  tiny_dataset / "train" / f"{index:05d}", 1, False)
        # frames "none" writes the same files as "first"
        assert_scene_equals_files(make(index, "train", 1, "none"),
                                  tiny_dataset / "train" / f"{index:05d}", 1, False)
    for index in range(2):
        assert_scene_equals_files(make(index, "eval-id", 3, "all"),
                                  tiny_dataset / "eval-id" / f"{index:05d}", 3, True)


def test_threads_give_the_same_bytes():
    # four threads at once (each its own engine and OSMesa context) = one after the other
    want = {i: make(i, "train", 2, "first") for i in range(4)}
    got = {}

    def run(i):
        got[i] = make(i, "train", 2, "first")

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(4):
        for key in ("tracks", "visible", "poses", "image", "mask", "query_objects"):
            assert got[i][key].tobytes() == want[i][key].tobytes(), (i, key)
        assert got[i]["spec"] == want[i]["spec"]


def test_arrays_own_their_memory():
    a = make(0, "train", 1, "first")
    assert a["tracks"].flags.c_contiguous and a["tracks"].base is not None
    del a["spec"]
    b = {k: v.copy() for k, v in a.items()}
    del a
    assert all(v.size for v in b.values())


def test_bad_arguments_raise():
    import pytest

    for kwargs, match in [({"frames": "some"}, "--frames"), ({"split": "Train"}, "--split"),
                          ({"engine": "havok"}, "havok"), ({"grid": 7}, "--grid"),
                          ({"futures": 0}, "--futures"), ({"resolution": 0}, "--resolution"),
                          ({"preset": "movi-z"}, "movi-z")]:
        with pytest.raises(ValueError, match=match):
            ft.generate_scene(1, 0, **{"resolution": 64, "grid": 8, **kwargs})
    with pytest.raises(ValueError, match="scene_index"):
        ft.generate_scene(1, 100000)


def test_the_gil_is_released_while_generating():
    from test_score import ticks_while

    ticks = ticks_while(lambda: [make(i, "train", 2, "first") for i in range(3)])
    assert ticks > 20, ticks
