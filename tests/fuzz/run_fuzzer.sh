#!/bin/sh
# run_fuzzer.sh FUZZER WORK_CORPUS ARTIFACT_DIR SECONDS SEED_DIR...
# Runs one libFuzzer harness for SECONDS with the limits every input must keep (256 MB, 1 s per
# input). New inputs go to WORK_CORPUS, crash inputs to ARTIFACT_DIR; the seed folders (the
# corpus and the saved regression inputs) are only read. Exits non-zero on any finding.
set -e
fuzzer=$1 work=$2 artifacts=$3 seconds=$4
shift 4
mkdir -p "$work" "$artifacts"
seeds=""
for d in "$@"; do
  [ -d "$d" ] && seeds="$seeds $d"
done
# ASan keeps freed memory in a quarantine (256 MB by default), which would count against the
# RSS limit; a small one still catches use after free of the input's own allocations
ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=16}
# leaks inside third-party libraries only, each with its reason in the file
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(dirname "$0")/lsan.supp}
export ASAN_OPTIONS LSAN_OPTIONS
# shellcheck disable=SC2086
exec "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=256 -malloc_limit_mb=256 -timeout=1 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" $seeds
