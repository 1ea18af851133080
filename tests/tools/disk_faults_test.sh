#!/usr/bin/env bash
# The tools on a real full, read-only or wrong output location: a 3 MB tmpfs mounted by the
# test fills up during generate-dataset and run-benchmark, then is made read-only; an --out
# that is a regular file. Each time: exit code 2, a message naming the path and the system's
# reason, no file under its final name half written; after the fault is gone, the same command
# finishes byte-identical to an uninterrupted run.
#   disk_faults_test.sh BIN_DIR      (exit 77: skipped, no root or no tmpfs mount allowed)
set -euo pipefail
bin=$1
[ "$(id -u)" = 0 ] || { echo "skipped: mounting a tmpfs needs root"; exit 77; }
work=$(mktemp -d /tmp/ft_disk_faults.XXXXXX)
mnt=$work/mnt
mkdir "$mnt"
if ! mount -t tmpfs -o size=3m tmpfs "$mnt" 2>"$work/mount.err"; then
  echo "skipped: cannot mount a tmpfs here: $(cat "$work/mount.err")"
  rm -rf "$work"
  exit 77
fi
trap 'umount "$mnt" 2>/dev/null || true; rm -rf "$work"' EXIT

fail() { echo "FAIL: $*"; exit 1; }
# runs a tool expecting exit code 2 and a message with each of the further arguments
expect_refused() {
  local log=$1 cmd=$2
  shift 2
  local rc=0
  eval "$cmd" >"$log" 2>&1 || rc=$?
  [ "$rc" = 2 ] || { cat "$log"; fail "'$cmd' exited $rc, expected 2"; }
  for needle in "$@"; do
    grep -qF -- "$needle" "$log" || { cat "$log"; fail "'$cmd' did not say '$needle'"; }
  done
  echo "  exit 2: $(tail -1 "$log")"
}
# every file under $1 is complete: it equals the one in the reference tree $2, if that has it
no_half_written() {
  (cd "$1" && find . -type f) | while read -r f; do
    case $f in *.tmp.*) fail "temporary $f left behind" ;; esac
    if [ -f "$2/$f" ]; then cmp -s "$1/$f" "$2/$f" || fail "$f half written"; fi
  done
}

flags="--split eval-id --scenes 4 --futures 2 --frames all --seed 31 --threads 2"
"$bin/generate-dataset" --out "$work/ref" $flags >/dev/null

# disk full during generation, then room again
expect_refused "$work/full.log" "'$bin/generate-dataset' --out '$mnt/ds' $flags" \
  "No space left on device" "$mnt/ds"
no_half_written "$mnt/ds" "$work/ref"
mount -o remount,size=256m "$mnt"
"$bin/generate-dataset" --out "$mnt/ds" $flags >"$work/rerun.log"
diff -r "$work/ref" "$mnt/ds" || fail "the rerun after the disk was freed differs"
echo "generate-dataset: disk full -> exit 2 with the reason; rerun identical ($(grep -c . "$work/rerun.log") lines: $(head -1 "$work/rerun.log"))"

# disk full while run-benchmark writes its cache and leaderboard
bench="--data '$work/ref' --methods static,oracle-resim:bullet --samples 8 --threads 1"
"$bin/run-benchmark" --data "$work/ref" --methods static,oracle-resim:bullet --samples 8 \
  --threads 1 --out "$work/lb" >/dev/null
# leave 40 KiB free
used=$(df --output=used -B1 "$mnt" | tail -1)
mount -o remount,size=$((used + 40 * 1024)) "$mnt"
expect_refused "$work/bench_full.log" "'$bin/run-benchmark' $bench --out '$mnt/lb'" \
  "No space left on device" "$mnt/lb"
[ ! -f "$mnt/lb/leaderboard.csv" ] || fail "a leaderboard was written by a failed run"
no_half_written "$mnt/lb" "$work/lb"
mount -o remount,size=256m "$mnt"
eval "'$bin/run-benchmark' $bench --out '$mnt/lb'" >/dev/null
cmp "$work/lb/leaderboard.csv" "$mnt/lb/leaderboard.csv" || fail "leaderboard differs after the fault"
echo "run-benchmark: disk full -> exit 2 with the reason; rerun identical"

# a read-only file system
mount -o remount,ro "$mnt"
expect_refused "$work/ro.log" "'$bin/generate-dataset' --out '$mnt/ro' $flags" \
  "Read-only file system" "$mnt/ro"
expect_refused "$work/ro_bench.log" "'$bin/run-benchmark' $bench --out '$mnt/lb2'" \
  "Read-only file system" "$mnt/lb2"
mount -o remount,rw "$mnt"

# --out names a regular file
touch "$work/a_file"
expect_refused "$work/file.log" "'$bin/generate-dataset' --out '$work/a_file' $flags" "$work/a_file"
expect_refused "$work/file_bench.log" "'$bin/run-benchmark' $bench --out '$work/a_file'" \
  "$work/a_file"
echo "read-only and not-a-folder outputs: exit 2 naming the path"
