"""A minimal PyTorch training loop on scenes generated on the fly (no dataset on disk).

    PYTHONPATH=build/python python3 examples/train_regression_torch.py --steps 100

A small CNN regresses, from frame 0, the displacement of every query point over the future
(future 0 of each scene): a deterministic baseline, trained on OnTheFlyDataset.
"""
import argparse

import torch
from torch import nn

from futuretracks.torch import OnTheFlyDataset

p = argparse.ArgumentParser()
p.add_argument("--steps", type=int, default=100)
p.add_argument("--scenes", type=int, default=2000, help="training scenes (indices 0..N-1)")
p.add_argument("--resolution", type=int, default=128)
p.add_argument("--grid", type=int, default=16)
p.add_argument("--frames", type=int, default=24)
p.add_argument("--workers", type=int, default=0)
a = p.parse_args()

data = OnTheFlyDataset(seed=0, scenes=a.scenes, resolution=a.resolution, grid=a.grid,
                       frames_per_future=a.frames)
loader = torch.utils.data.DataLoader(data, batch_size=2, num_workers=a.workers)
model = nn.Sequential(  # image [3, H, W] -> displacements [T * 2, G, G]
    nn.Conv2d(3, 32, 5, padding=2), nn.ReLU(), nn.AdaptiveAvgPool2d(a.grid),
    nn.Conv2d(32, 64, 3, padding=1), nn.ReLU(), nn.Conv2d(64, a.frames * 2, 1))
opt = torch.optim.Adam(model.parameters(), lr=1e-3)
torch.manual_seed(0)
step = 0
while step < a.steps:
    for batch in loader:
        tracks = batch["tracks"][:, 0]                   # [B, T, G, G, 2], future 0
        target = (tracks - tracks[:, :1]) / a.resolution  # displacement from frame 0
        target = target.permute(0, 1, 4, 2, 3).flatten(1, 2)  # [B, T * 2, G, G]
        loss = nn.functional.mse_loss(model(batch["image"]), target)
        opt.zero_grad()
        loss.backward()
        opt.step()
        step += 1
        print(f"step {step} loss {loss.item():.6f}", flush=True)
        if step == a.steps:
            break
