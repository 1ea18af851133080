"""futuretracks from Python: read datasets, score predictions, generate scenes in memory.

The functions run futuretracks' C++ core (the extension module ``futuretracks._core``): the
same checks, numbers and bytes as the command-line tools ``generate-dataset`` and
``run-benchmark`` (docs/python.md).

- ``score(gt, pred, objects=None, fvmd_accel="reference", threads=0, clip_frame=None,
  clip_margin=1.0)``: ``run-benchmark score`` on arrays; ``metric_columns()``: its keys;
- ``open_dataset(root)``: a dataset written by ``generate-dataset``, scene by scene;
- ``generate_scene(seed, scene_index, ...)``: one scene as ``generate-dataset`` writes it;
- ``write_predictions(root, split, scene_id, tracks)``: predictions for ``run-benchmark
  --methods external:NAME=DIR``;
- ``trained_on(checkpoint)``: the data a forecaster checkpoint was trained on (no LibTorch);
- ``futuretracks.torch``: PyTorch datasets over the two (imported on its own).
"""
import os as _os

from . import _core
from ._core import generate_scene, metric_columns, score, trained_on, write_predictions
from ._dataset import Dataset, Scene, Split, open_dataset

__version__ = _core.__version__
__all__ = [
    "Dataset",
    "Scene",
    "Split",
    "generate_scene",
    "metric_columns",
    "open_dataset",
    "score",
    "trained_on",
    "write_predictions",
]

# A forked child (a DataLoader worker) makes its own engine and OSMesa context: the parent's,
# cached for the forking thread, belongs to the parent.
_os.register_at_fork(after_in_child=_core._forget_thread_worker)
