"""futuretracks.trained_on(): the data a forecaster checkpoint was trained on, read from its
config.json without LibTorch."""
import json
import os
import subprocess
import sys

import pytest

import futuretracks as ft
from conftest import BIN, SOURCE, TINY, tool

SHIPPED = SOURCE / "model" / "checkpoints"
UNKNOWN = dict(preset=None, engine=None, resolution=None, grid=None, frames=None)


def copy_config(variant, tmp_path, edit):
    """A folder holding the shipped checkpoint's config.json, changed by `edit(config)`."""
    config = json.loads((SHIPPED / variant / "config.json").read_text())
    edit(config)
    folder = tmp_path / f"{variant}-edited"
    folder.mkdir()
    (folder / "config.json").write_text(json.dumps(config))
    return folder


def test_shipped_checkpoints_record_their_data():
    # trained on a train split of this generator version, at the dataset's defaults
    version = ft.__version__
    for variant in ("forecaster", "regression", "raw-flow"):
        assert ft.trained_on(SHIPPED / variant) == dict(
            version=version, recorded=True, preset="movi-a", engine="bullet", resolution=256,
            grid=32, frames=24)
    assert ft.trained_on(str(SHIPPED / "forecaster"))["version"] == version  # str or PathLike


def test_a_recorded_identity_and_another_version(tmp_path):
    generator = dict(version="0.2.0", preset="movi-a-ood", engine="ode", resolution=128,
                     grid=16, frames=12)

    def record(config):
        config["training"]["data"]["generator"] = generator

    assert ft.trained_on(copy_config("forecaster", tmp_path, record)) == dict(generator,
                                                                              recorded=True)

    def older_version(config):  # a record from before the data identity
        del config["training"]["data"]["generator"]
        config["training"]["version"] = "0.0.9"

    assert ft.trained_on(copy_config("regression", tmp_path, older_version)) == dict(
        version="0.0.9", recorded=False, **UNKNOWN)


def test_what_train_forecaster_records(tiny_dataset, tmp_path):
    # a checkpoint written now records its training split's identity, as dataset.json says
    if not (BIN / "train-forecaster").exists():
        pytest.skip("train-forecaster not built (no LibTorch)")
    patch = 4
    model = dict(frames=TINY["frames_per_future"], grid=TINY["grid"],
                 resolution=TINY["resolution"], grid_offset=TINY["resolution"] / TINY["grid"] / 2,
                 grid_stride=TINY["resolution"] / TINY["grid"], image_size=16, image_tokens=4,
                 cnn_width=8, motion_mask_width=0, point_decoder_width=0, patch=patch,
                 latent_channels=4, fourier_features=4, sampling_steps=2,
                 denoiser=dict(width=16, heads=2, blocks=1, mlp_ratio=2))
    recipe = tmp_path / "recipe.json"
    recipe.write_text(json.dumps(dict(model=model, regression=dict(steps=2, batch_size=2))))
    tool("train-forecaster", "--data", tiny_dataset, "--out", tmp_path / "model", "--config",
         recipe, "--stages", "regression", "--threads", 1)
    manifest = json.loads((tiny_dataset / "dataset.json").read_text())
    split = manifest["splits"]["train"]["config"]
    assert ft.trained_on(tmp_path / "model" / "regression") == dict(
        version=manifest["generator"]["version"], preset=split["preset"], engine=split["engine"],
        resolution=TINY["resolution"], grid=TINY["grid"], frames=TINY["frames_per_future"],
        recorded=True)


def test_reading_a_record_loads_no_libtorch():
    code = ("import futuretracks, sys; futuretracks.trained_on(sys.argv[1]); "
            "print(open('/proc/self/maps').read())")
    maps = subprocess.run([sys.executable, "-c", code, str(SHIPPED / "forecaster")],
                          capture_output=True, text=True, check=True, env=os.environ).stdout
    assert "_core" in maps and "libtorch" not in maps and "libc10" not in maps


def test_bad_checkpoints_raise_naming_the_file(tmp_path):
    with pytest.raises(ValueError, match=f"'{tmp_path}': no config.json"):
        ft.trained_on(tmp_path)
    (tmp_path / "config.json").write_text("{not json")
    with pytest.raises(ValueError, match=f"'{tmp_path / 'config.json'}' is not valid JSON"):
        ft.trained_on(tmp_path)
    (tmp_path / "config.json").write_text(json.dumps({"format": "futuretracks-dataset"}))
    with pytest.raises(ValueError, match="not a 'futuretracks-forecaster' file"):
        ft.trained_on(tmp_path)

    def newer(config):
        config["format_version"] = 2

    with pytest.raises(ValueError, match="unsupported format_version"):
        ft.trained_on(copy_config("forecaster", tmp_path, newer))

    def half_record(config):
        config["training"]["data"]["generator"] = {"version": "0.3.0"}

    with pytest.raises(ValueError, match="training.data.generator must hold version, preset"):
        ft.trained_on(copy_config("raw-flow", tmp_path, half_record))
