from os import PathLike
from typing import Any, Dict, Iterator, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_ArrayOrPath = Union[npt.ArrayLike, str, PathLike]

def score(
    gt: _ArrayOrPath,
    pred: _ArrayOrPath,
    objects: Optional[_ArrayOrPath] = None,
    fvmd_accel: str = "reference",
    threads: int = 0,
    clip_frame: Optional[Tuple[int, int]] = None,
    clip_margin: float = 1.0,
) -> Dict[str, Any]:
    """run-benchmark score on arrays: the dict its --json report holds, bit for bit."""

def metric_columns() -> List[Dict[str, Any]]:
    """The metrics of score() and the leaderboard in key order: key, title, unit, better,
    interval, table."""

def generate_scene(
    seed: int,
    scene_index: int,
    split: str = "train",
    preset: str = "movi-a",
    futures: int = 1,
    engine: str = "bullet",
    frames: str = "first",
    resolution: int = 256,
    grid: int = 32,
    frames_per_future: int = 24,
) -> Dict[str, Any]:
    """One scene as generate-dataset writes it: image, mask, tracks, visible, query_objects,
    poses (and frames, frame_masks with frames="all") as NumPy arrays, spec (scene.json)."""

def write_predictions(
    root: Union[str, PathLike], split: str, scene_id: Union[str, int], tracks: npt.ArrayLike
) -> str:
    """Writes root/<split>/<scene_id>/tracks.npy for run-benchmark's external:NAME=root."""

def trained_on(checkpoint: Union[str, PathLike]) -> Dict[str, Any]:
    """The data a forecaster checkpoint was trained on: version, preset, engine, resolution,
    grid, frames and recorded (False, the rest None, for a record that predates them)."""

class Scene:
    @property
    def id(self) -> str: ...
    @property
    def index(self) -> int: ...
    @property
    def dir(self) -> str: ...
    @property
    def spec(self) -> Dict[str, Any]: ...
    @property
    def tracks(self) -> np.ndarray: ...
    @property
    def visible(self) -> np.ndarray: ...
    @property
    def query_objects(self) -> np.ndarray: ...
    @property
    def poses(self) -> np.ndarray: ...
    @property
    def image(self) -> np.ndarray: ...
    @property
    def mask(self) -> np.ndarray: ...
    def frame(self, future: int, t: int) -> Tuple[np.ndarray, np.ndarray]: ...

class Split:
    name: str
    info: Dict[str, Any]
    @property
    def futures(self) -> int: ...
    @property
    def frames(self) -> int: ...
    @property
    def grid(self) -> int: ...
    @property
    def ids(self) -> List[str]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Scene: ...
    def __iter__(self) -> Iterator[Scene]: ...

class Dataset:
    root: str
    @property
    def splits(self) -> List[str]: ...
    def split(self, name: str) -> Split: ...

def open_dataset(root: Union[str, PathLike]) -> Dataset:
    """A dataset written by generate-dataset (dataset.json checked on opening)."""
