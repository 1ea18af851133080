"""The package installs into a virtual environment offline, with Debian's packages only (the
command of docs/python.md), and imports from any folder."""
import os
import subprocess
import sys
import venv
from pathlib import Path

BUILD = Path(os.environ.get("FT_BUILD_DIR", "build"))


def test_install_into_a_venv(tmp_path):
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(env_dir)
    subprocess.run(["cmake", "--install", str(BUILD), "--component", "python", "--prefix",
                    str(env_dir)], check=True, capture_output=True)
    python = env_dir / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    code = ("import futuretracks as ft, numpy as np, os;"
            "g = np.random.default_rng(0).normal(size=(1, 2, 16, 4, 4, 2)).astype(np.float32);"
            "print(os.path.dirname(ft.__file__)); print(ft.score(g, g)['best_of_k'])")
    r = subprocess.run([str(python), "-c", code], cwd=tmp_path, env=env, capture_output=True,
                       text=True, check=True)
    where, best = r.stdout.split()
    assert Path(where).resolve().is_relative_to(env_dir.resolve())
    assert float(best) == 0.0
