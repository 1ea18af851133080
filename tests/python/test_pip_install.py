"""`pip install --no-build-isolation .` (pyproject.toml, setup.py), offline, with Debian's
packages only (docs/python.md): into a virtual environment made with --system-site-packages,
and as a wheel for the system interpreter (--user). The installed package imports from another
folder, gives run-benchmark's scores and generate-dataset's scenes (the package's own tests, run
by the installed interpreter), and `pip uninstall` leaves no file behind.

The pip build reuses this build folder (FT_BUILD_DIR, set by CTest): it builds the extension's
target there (already up to date) instead of configuring build-python anew."""
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

from conftest import SOURCE, tool

BUILD = Path(os.environ.get("FT_BUILD_DIR", "build")).resolve()
PIP = ["-m", "pip", "--disable-pip-version-check", "--no-input"]
OFFLINE = ["--no-build-isolation", "--no-index", "--no-cache-dir"]
# the package's tests that compare it with the tools (they use conftest's tools and datasets)
CHECKS = [f"{SOURCE}/tests/python/test_score.py::test_score_equals_cli_json[reference]",
          f"{SOURCE}/tests/python/test_generate.py::test_equals_generate_dataset"]
WHERE = ("import futuretracks, importlib.metadata as m, pathlib;"
         "print(pathlib.Path(futuretracks.__file__).resolve().parent);"
         "print(futuretracks.__version__, m.version('futuretracks'))")


def clean_env(**extra) -> dict:
    """The environment without PYTHONPATH (which points the other tests at the build folder)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(FT_BUILD_DIR=str(BUILD), **extra)
    return env


def run(command, cwd, env) -> subprocess.CompletedProcess:
    r = subprocess.run([str(c) for c in command], cwd=cwd, env=env, capture_output=True,
                       text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, command))} failed ({r.returncode}):\n"
                             f"{r.stdout}\n{r.stderr}")
    return r


def tree(root: Path) -> set:
    """Every file, link and folder under `root`, relative."""
    return {str(p.relative_to(root)) for p in root.rglob("*")}


def tools_version() -> str:
    return tool("run-benchmark", "--version").stdout.split()[-1]


def package_files() -> set:
    """The files CMake's python component installs, as the build folder lays them out."""
    return {p.name for p in (BUILD / "python" / "futuretracks").iterdir() if p.is_file()}


def assert_installed(python: Path, site: Path, cwd: Path, env: dict) -> None:
    where, version, dist_version = run([python, "-c", WHERE], cwd, env).stdout.split()
    assert Path(where) == (site / "futuretracks").resolve()
    assert version == dist_version == tools_version()


def test_pip_install_into_a_venv_then_uninstall(tmp_path):
    venv, elsewhere = tmp_path / "venv", tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = clean_env()
    run([sys.executable, "-m", "venv", "--system-site-packages", venv], tmp_path, env)
    python = venv / "bin" / "python"
    before = tree(venv)

    run([python, *PIP, "install", *OFFLINE, SOURCE], elsewhere, env)
    site = Path(run([python, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"],
                    elsewhere, env).stdout.strip())
    assert site.resolve().is_relative_to(venv.resolve())
    assert_installed(python, site, elsewhere, env)
    installed = {p.name for p in (site / "futuretracks").iterdir() if p.is_file()}
    assert installed == package_files()
    # the installed package equals the tools: run-benchmark score, generate-dataset
    checks = run([python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--basetemp",
                  tmp_path / "checks", *CHECKS], elsewhere, env)
    assert f"{len(CHECKS)} passed" in checks.stdout, checks.stdout

    run([python, *PIP, "uninstall", "-y", "futuretracks"], elsewhere, env)
    assert tree(venv) == before


def test_pip_wheel_installs_for_the_system_interpreter(tmp_path):
    wheels, user, elsewhere = tmp_path / "wheels", tmp_path / "user", tmp_path / "elsewhere"
    elsewhere.mkdir()
    # --user into a folder of the test's own (PYTHONUSERBASE) instead of ~/.local
    env = clean_env(PYTHONUSERBASE=str(user))
    run([sys.executable, *PIP, "wheel", *OFFLINE, "--no-deps", "-w", wheels, SOURCE],
        elsewhere, env)
    [wheel] = wheels.iterdir()
    tag = "cp%d%d" % sys.version_info[:2]
    assert wheel.name == f"futuretracks-{tools_version()}-{tag}-{tag}-linux_x86_64.whl"
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        core = next(n for n in names if n.startswith("futuretracks/_core."))
        built = BUILD / "python" / core
        assert z.read(core) == built.read_bytes()  # the build's extension, byte for byte
    assert {n.split("/", 1)[1] for n in names if n.startswith("futuretracks/")} == package_files()
    assert all(n.startswith(("futuretracks/", f"futuretracks-{tools_version()}.dist-info/"))
               for n in names)

    # Debian marks the system interpreter externally managed: --user needs the override
    if (Path(sysconfig.get_path("stdlib")) / "EXTERNALLY-MANAGED").is_file():
        refused = subprocess.run([sys.executable, *PIP, "install", "--user", "--no-index", wheel],
                                 cwd=elsewhere, env=env, capture_output=True, text=True)
        assert refused.returncode != 0 and "externally-managed-environment" in refused.stderr
    run([sys.executable, *PIP, "install", "--user", "--break-system-packages", "--no-index",
         wheel], elsewhere, env)
    site = Path(run([sys.executable, "-c", "import site; print(site.getusersitepackages())"],
                    elsewhere, env).stdout.strip())
    assert_installed(Path(sys.executable), site, elsewhere, env)
    run([sys.executable, "-c", "import futuretracks, numpy as np;"
         "g = np.zeros((1, 2, 16, 4, 4, 2), np.float32); assert futuretracks.score(g, g)"
         "['best_of_k'] == 0.0"], elsewhere, env)

    run([sys.executable, *PIP, "uninstall", "-y", "--break-system-packages", "futuretracks"],
        elsewhere, env)
    assert [p for p in user.rglob("*") if not p.is_dir()] == []


def test_an_unconfigured_build_folder_is_named(tmp_path):
    env = clean_env()
    env["FT_BUILD_DIR"] = str(tmp_path / "none")
    r = subprocess.run([sys.executable, *PIP, "wheel", *OFFLINE, "--no-deps", "-w",
                        tmp_path / "wheels", SOURCE], cwd=tmp_path, env=env, capture_output=True,
                       text=True)
    assert r.returncode != 0
    assert (f"FT_BUILD_DIR='{tmp_path / 'none'}' is not a configured CMake build folder"
            in r.stdout + r.stderr)
    assert not (tmp_path / "none").exists() and not list((tmp_path / "wheels").glob("*.whl"))
