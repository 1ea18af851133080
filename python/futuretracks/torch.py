"""PyTorch datasets over futuretracks data (needs torch; Debian's python3-torch).

- ``TrackDataset(root, split)``: map-style, one sample per scene of a generated split;
- ``OnTheFlyDataset(seed, ...)``: iterable, scenes made by ``generate_scene`` as they are read,
  with no disk in between.

A sample is a dict of tensors: ``image`` float32 [3, H, W] in [0, 1] (frame 0), ``tracks``
float32 [F, T, G, G, 2] (px), ``visible`` bool [F, T, G, G], ``query_objects`` int64 [G, G], and
``index`` (the scene index). A sample depends on its scene index only, never on the worker
that made it, so ``num_workers`` changes nothing: a map-style loader yields the same batches,
and an iterable one (each worker takes every num_workers-th scene, interleaved back in index
order by the loader) the same samples, in the same order with ``batch_size=1``.
"""
from typing import Callable, Dict, Iterator, Optional

import numpy as np
import torch
import torch.utils.data

from . import _core
from ._dataset import open_dataset

Sample = Dict[str, torch.Tensor]


def _sample(image, tracks, visible, query_objects, index: int) -> Sample:
    image = torch.from_numpy(np.array(image, dtype=np.float32)).permute(2, 0, 1) / 255.0
    return {
        "image": image.contiguous(),
        "tracks": torch.from_numpy(np.array(tracks, dtype=np.float32)),
        "visible": torch.from_numpy(np.array(visible) != 0),
        "query_objects": torch.from_numpy(np.array(query_objects, dtype=np.int64)),
        "index": torch.tensor(index, dtype=torch.int64),
    }


class TrackDataset(torch.utils.data.Dataset):
    """The scenes of split `split` of the dataset at `root`, one sample per scene."""

    def __init__(self, root, split: str, transform: Optional[Callable[[Sample], Sample]] = None):
        self.root = str(root)
        self.split_name = split
        self.transform = transform
        self._split = open_dataset(self.root).split(split)  # checks the manifest now

    def __len__(self) -> int:
        return len(self._split)

    def __getitem__(self, i: int) -> Sample:
        scene = self._split[i]
        s = _sample(scene.image, scene.tracks, scene.visible, scene.query_objects, scene.index)
        return self.transform(s) if self.transform else s


class OnTheFlyDataset(torch.utils.data.IterableDataset):
    """Scenes start, start + 1, ... start + scenes - 1 of `generate_scene(seed, index, **kw)`.

    `generate` holds generate_scene's other arguments (split, preset, futures, engine,
    resolution, grid, frames_per_future); frames is always "first". The samples are those of
    a dataset generate-dataset would write with the same seed and flags.
    """

    def __init__(self, seed: int, scenes: int = 1000, start: int = 0,
                 transform: Optional[Callable[[Sample], Sample]] = None, **generate):
        if scenes < 1 or start < 0 or start + scenes > 100000:
            raise ValueError(f"scenes, start: expected scene indices start..start + scenes - 1 "
                             f"in 0..99999, got start {start}, scenes {scenes}")
        if "frames" in generate:
            raise ValueError("frames: OnTheFlyDataset makes frame 0 only")
        self.seed = seed
        self.scenes = scenes
        self.start = start
        self.transform = transform
        self.generate = generate

    def __len__(self) -> int:
        return self.scenes

    def scene(self, index: int) -> Sample:
        """The sample of scene `index`."""
        a = _core.generate_scene(self.seed, index, frames="first", **self.generate)
        s = _sample(a["image"], a["tracks"], a["visible"], a["query_objects"], index)
        return self.transform(s) if self.transform else s

    def __iter__(self) -> Iterator[Sample]:
        info = torch.utils.data.get_worker_info()
        worker, workers = (0, 1) if info is None else (info.id, info.num_workers)
        for k in range(worker, self.scenes, workers):
            yield self.scene(self.start + k)
