from os import PathLike
from typing import Any, Callable, Dict, Iterator, Optional, Union

import torch
import torch.utils.data

Sample = Dict[str, torch.Tensor]

class TrackDataset(torch.utils.data.Dataset):
    root: str
    split_name: str
    transform: Optional[Callable[[Sample], Sample]]
    def __init__(
        self,
        root: Union[str, PathLike],
        split: str,
        transform: Optional[Callable[[Sample], Sample]] = None,
    ) -> None: ...
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Sample: ...

class OnTheFlyDataset(torch.utils.data.IterableDataset):
    seed: int
    scenes: int
    start: int
    transform: Optional[Callable[[Sample], Sample]]
    generate: Dict[str, Any]
    def __init__(
        self,
        seed: int,
        scenes: int = 1000,
        start: int = 0,
        transform: Optional[Callable[[Sample], Sample]] = None,
        **generate: Any,
    ) -> None: ...
    def __len__(self) -> int: ...
    def scene(self, index: int) -> Sample: ...
    def __iter__(self) -> Iterator[Sample]: ...
