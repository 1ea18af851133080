#!/usr/bin/env bash
# Checks that every C++ file git tracks (or would track) is formatted as .clang-format says:
# prints the files that differ and exits 1, or exits 0. With --fix, formats them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cc' '*.h' '*.h.in' | grep -v '\.h\.in$')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# one clang-format per batch of files, the batches on every core (a process per file spends
# most of its time starting up); each file that differs is named in a "code should be
# clang-formatted" diagnostic, and any other failure of clang-format fails the check
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${files[@]}" |
  xargs -0 -P "$(nproc)" -n 32 clang-format --dry-run --Werror 2>"$log" >/dev/null || status=$?
mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' "$log" | sort -u)
if [ "$status" != 0 ] && [ ${#bad[@]} = 0 ]; then
  cat "$log" >&2
  echo "format: clang-format failed (exit $status)" >&2
  exit 1
fi
if [ ${#bad[@]} -gt 0 ]; then
  printf 'not formatted (scripts/check_format.sh --fix formats them):\n'
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "format: ${#files[@]} C++ files match .clang-format"
