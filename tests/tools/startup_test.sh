#!/usr/bin/env bash
# What the tools load at start-up: the commands that need neither LibTorch nor OpenCV
# (--version, --help, --list, score, a benchmark of the static method, generate-dataset) start
# without them (the glibc loader's LD_DEBUG=files log lists every shared object a process
# opens); the LibTorch methods, the dis-flow tracker and `generate-dataset preview` load theirs
# on demand (core/shared_library.h); a copy of the tools without their library folder fails
# those commands with exit 2 naming the library.
#   startup_test.sh BIN_DIR
set -euo pipefail
bin=$(cd "$1" && pwd)
libdir=$(cd "$bin/.." && ls -d lib*/futuretracks | head -n1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
torch=0
[ -f "$bin/../$libdir/libft_torch_methods.so" ] && torch=1
heavy='libtorch|libc10|libopencv|libavcodec|libgst'

# loaded "$@": the shared objects the command opened (it must succeed)
loaded() { LD_DEBUG=files "$@" 2>&1 >/dev/null | sed -n 's/.*file=\([^ ]*\) .*/\1/p' | sort -u; }
fail() { echo "FAIL: $*"; exit 1; }

"$bin/generate-dataset" --out data --split eval-id --scenes 1 --futures 2 --seed 3 \
  --frames all >/dev/null
python3=$(command -v python3)
"$python3" - <<'PY'
import struct
def save(path, shape, k):
    n = 1
    for s in shape: n *= s
    h = "{'descr': '<f4', 'fortran_order': False, 'shape': %s, }" % (tuple(shape),)
    h += " " * (63 - (10 + len(h)) % 64) + "\n"
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(h)) + h.encode())
        f.write(struct.pack("<%df" % n, *[(i * k) % 251 + 0.5 for i in range(n)]))
save("gt.npy", (2, 3, 17, 8, 8, 2), 7)
save("pred.npy", (2, 4, 17, 8, 8, 2), 11)
PY

quick=(
  "$bin/run-benchmark --version"
  "$bin/run-benchmark --help"
  "$bin/run-benchmark --list"
  "$bin/run-benchmark score --gt gt.npy --pred pred.npy --json score.json --threads 1"
  "$bin/run-benchmark --data data --methods static --trackers none --samples 2 --out lb-static"
  "$bin/generate-dataset --version"
  "$bin/generate-dataset --help"
  "$bin/generate-dataset --out data2 --split eval-id --scenes 1 --futures 1 --seed 4"
)
for cmd in "${quick[@]}"; do
  # shellcheck disable=SC2086
  if loaded $cmd | grep -E "$heavy"; then fail "$cmd loads the libraries above"; fi
done
test -f score.json
test -f lb-static/leaderboard.json

# the dis-flow tracker loads OpenCV on demand
loaded "$bin/run-benchmark" --data data --methods static --trackers dis-flow --samples 2 \
  --out lb-flow --threads 1 >opened.txt
grep -q "libft_flow_tracker.so" opened.txt || fail "dis-flow did not load libft_flow_tracker.so"
grep -q "libopencv_video" opened.txt || fail "dis-flow did not load OpenCV"
grep -q '"dis-flow"' lb-flow/leaderboard.json

# --list names the LibTorch methods without loading them
if [ "$torch" = 1 ]; then
  list=$("$bin/run-benchmark" --list)
  for m in forecaster forecaster-2f regression raw-flow; do
    grep -q "^$m	" <<<"$list" || fail "--list does not name $m"
  done
  # a LibTorch method loads its library (and LibTorch) on demand
  loaded "$bin/run-benchmark" --data data --methods regression --samples 2 --out lb-reg \
    --threads 1 >opened.txt
  grep -q "libft_torch_methods.so" opened.txt || fail "regression did not load its library"
  grep -q "libtorch" opened.txt || fail "regression did not load LibTorch"
  grep -q '"regression"' lb-reg/leaderboard.json
fi

# the preview loads the video writer on demand
loaded "$bin/generate-dataset" preview data/eval-id/00000 --preview-out prev >opened.txt
grep -q "libft_preview_writer.so" opened.txt || fail "preview did not load libft_preview_writer.so"
grep -q "libopencv_videoio" opened.txt || fail "preview did not load OpenCV's video writer"
test -s prev/preview_f000.mp4

# the tools without their library folder: exit 2 naming the library and the loader's reason
mkdir -p lone/bin
cp "$bin/run-benchmark" "$bin/generate-dataset" lone/bin/
set +e
lone/bin/generate-dataset preview data/eval-id/00000 --preview-out prev2 2>err.txt
rc=$?
set -e
[ "$rc" = 2 ] || fail "preview without its library: exit $rc, expected 2"
grep -q "lone/$libdir/libft_preview_writer.so.*cannot open shared object file" err.txt ||
  fail "unexpected message: $(cat err.txt)"
if [ "$torch" = 1 ]; then
  set +e
  lone/bin/run-benchmark --data data --methods regression --samples 2 --out lb2 2>err.txt
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "regression without its library: exit $rc, expected 2"
  grep -q "lone/$libdir/libft_torch_methods.so.*cannot open shared object file" err.txt ||
    fail "unexpected message: $(cat err.txt)"
  test ! -e lb2/leaderboard.json
fi
lone/bin/run-benchmark --list >/dev/null  # needs no library
echo "startup test: quick commands load neither LibTorch nor OpenCV; on-demand" \
  "libraries load when needed and fail with exit 2 when missing"
