"""pip's build of the Python package futuretracks (metadata in pyproject.toml; docs/python.md).

The package is what CMake builds and installs as its `python` component: the extension module
`futuretracks._core` and the files of python/futuretracks. This script builds only that target
with the project's CMake and hands the installed package folder to setuptools, so a wheel holds
exactly the files `cmake --install --component python` installs.

  FT_BUILD_DIR   an existing CMake build folder to build the module in (e.g. the `build` of
                 scripts/setup.sh: nothing is recompiled then); it is not reconfigured.
                 Default: build-python in the source tree, configured here for the module only
                 (no tests, no speed programs), the same compile options as any build.
  FT_JOBS        parallel build jobs (default: the number of cores)
  FT_CMAKE_ARGS  extra configure arguments for build-python, split at spaces
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent
TARGET = "ft_python_core"  # python/CMakeLists.txt


def project_version() -> str:
    """The version of `project(futuretracks VERSION x.y.z ...)` in CMakeLists.txt."""
    text = (SOURCE / "CMakeLists.txt").read_text()
    match = re.search(r"^project\(futuretracks\s+VERSION\s+([0-9][0-9.]*)", text, re.MULTILINE)
    if match is None:
        sys.exit(f"setup.py: {SOURCE / 'CMakeLists.txt'}: expected a line "
                 "'project(futuretracks VERSION x.y.z ...)'")
    return match.group(1)


def cmake_build_dir() -> "tuple[Path, bool]":
    """(the CMake build folder, whether it is the user's own, named by FT_BUILD_DIR)."""
    named = os.environ.get("FT_BUILD_DIR")
    if named:
        return (SOURCE / named).resolve(), True
    return SOURCE / "build-python", False


def run(command: list, what: str) -> None:
    print("setup.py:", " ".join(map(str, command)), flush=True)
    result = subprocess.run([str(c) for c in command])
    if result.returncode != 0:
        sys.exit(f"setup.py: {what} failed (exit code {result.returncode}): "
                 f"{' '.join(map(str, command))}")


class CMakeBuild(build_ext):
    """Builds and installs CMake's python component, then copies the package into build_lib."""

    def run(self):
        if self.inplace:
            sys.exit("setup.py: editable installs are not supported; build with CMake and use "
                     "PYTHONPATH=<build>/python instead (docs/python.md)")
        build, named = cmake_build_dir()
        if named and not (build / "CMakeCache.txt").is_file():
            sys.exit(f"setup.py: FT_BUILD_DIR='{build}' is not a configured CMake build folder "
                     "(no CMakeCache.txt); configure it first or leave FT_BUILD_DIR unset")
        if not named:
            run(["cmake", "-S", SOURCE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 "-DFT_WITH_PYTHON=ON", "-DFT_BUILD_TESTS=OFF", "-DFT_BUILD_PERF=OFF",
                 f"-DPython3_EXECUTABLE={sys.executable}",
                 *os.environ.get("FT_CMAKE_ARGS", "").split()], "configuring")
        jobs = os.environ.get("FT_JOBS") or str(os.cpu_count() or 1)
        run(["cmake", "--build", build, "--target", TARGET, "-j", jobs],
            f"building {TARGET} in '{build}' (is the Python module configured there? "
            "FT_WITH_PYTHON, docs/python.md)")

        stage = Path(self.build_temp).resolve() / "python-component"
        shutil.rmtree(stage, ignore_errors=True)
        run(["cmake", "--install", build, "--component", "python", "--prefix", stage],
            "installing the python component")
        found = sorted(stage.glob("lib/python*/site-packages/futuretracks"))
        if len(found) != 1:
            sys.exit(f"setup.py: expected one futuretracks folder in {stage}, found {found}")
        package = found[0]
        module = "_core" + sysconfig.get_config_var("EXT_SUFFIX")
        if not (package / module).is_file():
            built = sorted(p.name for p in package.glob("_core*"))
            sys.exit(f"setup.py: '{build}' builds the module for another interpreter ({built}); "
                     f"{sys.executable} needs {module}: configure that build with "
                     f"-DPython3_EXECUTABLE={sys.executable}")

        dest = Path(self.build_lib) / "futuretracks"
        shutil.rmtree(dest, ignore_errors=True)  # no file of an earlier build stays behind
        shutil.copytree(package, dest)
        self._outputs = [str(p) for p in sorted(dest.rglob("*")) if p.is_file()]

    def get_outputs(self):
        return getattr(self, "_outputs", [])


# setuptools' own work folders go into the CMake build folder, not the source tree
_build, _ = cmake_build_dir()
setup(
    version=project_version(),
    packages=[],  # the package comes whole from CMake (CMakeBuild)
    ext_modules=[Extension("futuretracks._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(_build / "setuptools")},
             "egg_info": {"egg_base": str(_build)}},
)
