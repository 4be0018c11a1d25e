#!/usr/bin/env bash
# Runs the AVOID core closed loop on BARN worlds with two builds of
# hibre-bench-barn-core and compares every avoid step bit for bit
# (`--trace W --trace-exact`: time, true pose, v, omega, mode, heading,
# nearest in hexadecimal floating point). Why: a change meant to make the core
# faster without changing its behaviour must give the same commands for the
# same scans; in closed loop a difference in any bit of a command moves the
# robot, so every later scan differs too and the first differing line shows
# where.
#
#   bench/barn/compare_traces.sh OLD_BIN NEW_BIN [WORLDS...]
#   (OLD_BIN, NEW_BIN: two hibre-bench-barn-core; WORLDS default: 0 6 ... 294)
# Exit 0 when every world's trace is identical, 1 otherwise.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_BIN NEW_BIN [WORLDS...]" >&2
  exit 2
fi
old="$1" new="$2"
shift 2
for b in "$old" "$new"; do
  [ -x "$b" ] || { echo "$0: $b is not an executable" >&2; exit 2; }
done
worlds=("$@")
[ ${#worlds[@]} -gt 0 ] || worlds=($(seq 0 6 294))
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
differ=0
for w in "${worlds[@]}"; do
  "$old" --worlds all --trace "$w" --trace-exact >"$tmp/old" 2>&1 || true
  "$new" --worlds all --trace "$w" --trace-exact >"$tmp/new" 2>&1 || true
  steps=$(($(wc -l <"$tmp/old") - 2))
  end="$(tail -n 1 "$tmp/new")"
  if cmp -s "$tmp/old" "$tmp/new"; then
    printf 'world %3d: identical, %d steps (%s)\n' "$w" "$steps" "$end"
  else
    differ=1
    line=$(cmp "$tmp/old" "$tmp/new" | sed -n 's/.* line \([0-9]*\).*/\1/p')
    printf 'world %3d: DIFFERS from line %s of %d\n' "$w" "${line:-?}" "$steps"
    diff <(sed -n "${line:-1}p" "$tmp/old") <(sed -n "${line:-1}p" "$tmp/new") | sed 's/^/  /' || true
  fi
done
exit "$differ"
