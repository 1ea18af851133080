"""open_dataset(): a futuretracks dataset (docs/format.md) as Python objects.

The manifest and every file are checked by the C++ readers (ft::dataset), so errors name the
file and what was expected; .npy arrays are memory-mapped, read-only.
"""
import json
from typing import Iterator, List, Tuple

import numpy as np

from . import _core

# array -> its file name in a scene folder, from the C++ layout (dataset/layout.h)
_ARRAYS = _core._SCENE_ARRAYS


def _dtype_name(array: np.ndarray) -> str:
    # the C++ readers' names for little-endian dtypes; anything else never matches
    d = array.dtype
    return d.name if d.byteorder in ("<", "|", "=") else d.str


class Scene:
    """One scene of a split: its scene.json, arrays and images.

    Arrays are NumPy arrays memory-mapped from the scene's .npy files (read-only), checked
    against the manifest's dtype and shape on first access; images are decoded on access.
    """

    def __init__(self, files: "_core._SceneFiles", split: "Split"):
        self._files = files
        self._split = split
        self._arrays = {}

    @property
    def id(self) -> str:
        """The scene id, "%05d" of its index (its folder name)."""
        return self._files.id

    @property
    def index(self) -> int:
        """The scene's index in its split."""
        return self._files.index

    @property
    def dir(self) -> str:
        """The scene's folder."""
        return self._files.dir

    @property
    def spec(self) -> dict:
        """scene.json as a dict (the scene as sampled and the record of each future)."""
        return json.loads(self._files.scene_json())

    def _array(self, name: str) -> np.ndarray:
        if name not in self._arrays:
            self._files.check_exists()
            path = self._files.path(name)
            try:
                array = np.load(path, mmap_mode="r", allow_pickle=False)
            except (ValueError, EOFError) as e:
                raise ValueError(f"'{path}': not a readable .npy file: {e}") from None
            if not array.flags.c_contiguous:
                raise ValueError(f"'{path}': expected C order (fortran_order False)")
            self._files.check_array(name, _dtype_name(array), list(array.shape))
            if name == _ARRAYS["tracks"]:
                self._files.check_tracks_finite(array)
            self._arrays[name] = array
        return self._arrays[name]

    @property
    def tracks(self) -> np.ndarray:
        """float32 [F, T, G, G, 2]: (x, y) px of every query point (tracks.npy)."""
        return self._array(_ARRAYS["tracks"])

    @property
    def visible(self) -> np.ndarray:
        """uint8 [F, T, G, G]: 1 visible, 0 not (visible.npy)."""
        return self._array(_ARRAYS["visible"])

    @property
    def query_objects(self) -> np.ndarray:
        """uint8 [G, G]: the instance id under each query point at frame 0 (query_objects.npy)."""
        return self._array(_ARRAYS["query_objects"])

    @property
    def poses(self) -> np.ndarray:
        """float32 [F, T, N, 7]: (x, y, z, qw, qx, qy, qz) per object (poses.npy)."""
        return self._array(_ARRAYS["poses"])

    @property
    def image(self) -> np.ndarray:
        """uint8 [H, W, 3]: frame 0, shaded (image.png)."""
        return self._files.image()

    @property
    def mask(self) -> np.ndarray:
        """uint8 [H, W]: frame 0's instance ids (mask.png)."""
        return self._files.mask()

    def frame(self, future: int, t: int) -> Tuple[np.ndarray, np.ndarray]:
        """(rgb uint8 [H, W, 3], mask uint8 [H, W]) of frame t of future `future`.

        Frame 0 is image.png and mask.png for every future; other frames exist only in splits
        generated with frames "all" (frames/fFFF/rgb_TTTTT.png, mask_TTTTT.png).
        """
        info = self._split.info
        if not (0 <= future < info["futures"] and 0 <= t < info["frames"]):
            raise IndexError(
                f"scene {self._split.name}/{self.id}: frame ({future}, {t}) out of range, "
                f"expected future < {info['futures']} and t < {info['frames']}")
        if self._files.has_frame(future, t):
            return self._files.frame(future, t)
        if t == 0:
            return self.image, self.mask
        raise ValueError(
            f"'{self._files.frame_path(future, t)}': not in the dataset; split "
            f"'{self._split.name}' keeps frames '{info['frames_kept']}' (every frame is kept "
            "with generate-dataset --frames all)")

    def __repr__(self) -> str:
        return f"<futuretracks.Scene {self._split.name}/{self.id}>"


class Split:
    """The scenes of one split, in index order: a sequence (len, [i], iteration)."""

    def __init__(self, manifest: "_core._Manifest", name: str):
        self._manifest = manifest
        self.info = manifest.split_info(name)
        self.name = name

    @property
    def futures(self) -> int:
        """F, futures per scene."""
        return self.info["futures"]

    @property
    def frames(self) -> int:
        """T, frames per future (frame 0 included)."""
        return self.info["frames"]

    @property
    def grid(self) -> int:
        """G, query points per side."""
        return self.info["grid"]

    @property
    def ids(self) -> List[str]:
        """The scene ids, in index order."""
        return [s[1] for s in self.info["scenes"]]

    def __len__(self) -> int:
        return len(self.info["scenes"])

    def __getitem__(self, i: int) -> Scene:
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"split '{self.name}' has {len(self)} scenes, no scene {i}")
        return Scene(self._manifest.scene(self.name, i), self)

    def __iter__(self) -> Iterator[Scene]:
        for i in range(len(self)):
            yield self[i]

    def __repr__(self) -> str:
        return f"<futuretracks.Split {self.name}: {len(self)} scenes>"


class Dataset:
    """A dataset root written by generate-dataset (its dataset.json checked on opening)."""

    def __init__(self, root):
        self._manifest = _core._Manifest(str(root))
        self.root = str(root)

    @property
    def splits(self) -> List[str]:
        """The split names, sorted."""
        return self._manifest.split_names()

    def split(self, name: str) -> Split:
        """The scenes of split `name`; ValueError naming the splits there are if absent."""
        return Split(self._manifest, name)

    def __repr__(self) -> str:
        return f"<futuretracks.Dataset {self.root}: {', '.join(self.splits)}>"


def open_dataset(root) -> Dataset:
    """Opens the dataset at `root` (the folder holding dataset.json).

    ValueError naming the file and field when the manifest is missing, not JSON, not a
    futuretracks manifest, of another format version, or malformed.
    """
    return Dataset(root)
