#!/usr/bin/env bash
# Installs every Debian package futuretracks needs (idempotent; run as root on Debian 12),
# then configures and builds the project in ./build (Release).
#   FT_BUILD_DIR   build folder (default: build)
#   FT_JOBS        parallel build jobs (default: number of cores)
#   FT_CMAKE_ARGS  extra configure arguments, split at spaces (e.g. -DFT_SANITIZE=thread)
#   FT_BUILD_TARGETS  the targets to build, split at spaces (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake git pkg-config ca-certificates
  libeigen3-dev nlohmann-json3-dev libcli11-dev libssl-dev
  libbullet-dev libode-dev
  libosmesa6-dev libpng-dev libopencv-dev libassimp-dev libqhull-dev libminizip-dev
  libtorch-dev libopenblas0-pthread
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy chromium clang-format clang clang-14 llvm-14 libclang-rt-14-dev
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-torch python3-pil python3-venv
  python3-pip python3-setuptools python3-wheel
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${FT_BUILD_DIR:-build}
JOBS=${FT_JOBS:-$(nproc)}
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${FT_CMAKE_ARGS:-}
# shellcheck disable=SC2086
cmake --build "$BUILD_DIR" -j "$JOBS" ${FT_BUILD_TARGETS:+--target $FT_BUILD_TARGETS}
