#!/usr/bin/env bash
# The backend switches (cmake/FtOptions.cmake), configured for real with LibTorch hidden from
# CMake: ON fails at configure time naming the option, AUTO leaves the part out and says so in
# core/config.h, and a value that is not AUTO/ON/OFF is refused.
#   options_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
hide_torch=(-DCMAKE_DISABLE_FIND_PACKAGE_Torch=TRUE -DFT_BUILD_TESTS=OFF -DFT_BUILD_PERF=OFF)

if cmake -S "$src" -B "$work/on" -DFT_WITH_TORCH=ON "${hide_torch[@]}" >"$work/on.log" 2>&1; then
  echo "FT_WITH_TORCH=ON configured without LibTorch"; exit 1
fi
grep -q "FT_WITH_TORCH=ON but" "$work/on.log" || { cat "$work/on.log"; exit 1; }

cmake -S "$src" -B "$work/auto" -DFT_WITH_TORCH=AUTO "${hide_torch[@]}" >"$work/auto.log" 2>&1 ||
  { cat "$work/auto.log"; exit 1; }
grep -q "#define FT_WITH_TORCH 0" "$work/auto/generated/core/config.h"
grep -q "#define FT_WITH_BULLET [01]" "$work/auto/generated/core/config.h"

if cmake -S "$src" -B "$work/bad" -DFT_WITH_ODE=maybe "${hide_torch[@]}" >"$work/bad.log" 2>&1; then
  echo "FT_WITH_ODE=maybe was accepted"; exit 1
fi
grep -q "expected AUTO, ON or OFF" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
echo "options test: ON fails without the package, AUTO leaves it out, bad values are refused"
