"""futuretracks.torch: samples do not depend on num_workers."""
import pytest

torch = pytest.importorskip("torch")
from futuretracks.torch import OnTheFlyDataset, TrackDataset  # noqa: E402

import futuretracks as ft  # noqa: E402
from conftest import TINY  # noqa: E402


def collect(dataset, workers, batch_size=None):
    loader = torch.utils.data.DataLoader(dataset, batch_size=batch_size, num_workers=workers)
    return list(loader)


def same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x.keys() == y.keys()
        for k in x:
            assert torch.equal(x[k], y[k]), k


def test_track_dataset_same_samples_for_any_workers(tiny_dataset):
    ds = TrackDataset(tiny_dataset, "eval-id")
    assert len(ds) == 2
    s = ds[1]
    scene = ft.open_dataset(tiny_dataset).split("eval-id")[1]
    assert torch.equal(s["tracks"], torch.from_numpy(scene.tracks.copy()))
    assert s["image"].shape == (3, 64, 64) and s["index"].item() == 1
    same(collect(ds, 0, 2), collect(ds, 2, 2))
    same(collect(TrackDataset(tiny_dataset, "train"), 0, 1),
         collect(TrackDataset(tiny_dataset, "train"), 2, 1))


def test_on_the_fly_same_samples_for_any_workers(tiny_dataset):
    kw = dict(resolution=TINY["resolution"], grid=TINY["grid"],
              frames_per_future=TINY["frames_per_future"])
    ds = OnTheFlyDataset(TINY["seed"], scenes=3, **kw)
    alone = collect(ds, 0)
    same(alone, collect(ds, 2))
    # the scenes generate-dataset wrote with the same seed and flags
    same([{k: v for k, v in s.items()} for s in alone],
         [TrackDataset(tiny_dataset, "train")[i] for i in range(3)])
