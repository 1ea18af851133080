#!/usr/bin/env bash
# `cmake --install` of a built tree into a temporary prefix, then, from another working folder:
# the installed tools run and find their shipped files inside the prefix, and a consumer project
# (tests/install/consumer) configures, builds and runs against find_package(futuretracks).
#   install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
cd "$work"  # nothing below may depend on the source or build folder

for tool in generate-dataset run-benchmark train-forecaster; do
  if [ -x "$build/bin/$tool" ]; then
    "$prefix/bin/$tool" --version
    [ -x "$prefix/bin/$tool" ] || { echo "missing $prefix/bin/$tool"; exit 1; }
  fi
done
test -f "$prefix/share/futuretracks/recipe.json"
test -f "$prefix/share/futuretracks/checkpoints/forecaster/config.json"
test ! -L "$prefix/share/futuretracks/checkpoints"  # a copy, not a link into the source tree

# the installed tools make a dataset and run a shipped LibTorch checkpoint on it
"$prefix/bin/generate-dataset" --out data --split eval-id --scenes 1 --futures 2 --seed 3 \
  --frames first >/dev/null
if [ -x "$prefix/bin/train-forecaster" ]; then
  methods=static,regression
else
  methods=static
fi
"$prefix/bin/run-benchmark" --data data --methods "$methods" --samples 2 --splits eval-id \
  --out report --threads 1 >/dev/null
grep -q '"regression"\|"static"' report/leaderboard.json

# a consumer project against the installed package
cmake -S "$src/tests/install/consumer" -B consumer-build -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/consumer-configure.log"
cmake --build consumer-build -j 2 >"$work/consumer-build.log"
./consumer-build/consumer
echo "install test: the prefix works from $work"
