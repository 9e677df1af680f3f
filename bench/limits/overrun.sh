#!/usr/bin/env bash
# How far past --time-limit every command runs (docs/results.md, "Limits"): the whole process's
# wall time divided by the limit, on structures large enough that no command finishes first.
#   bench/limits/overrun.sh [LIMIT_SECONDS] [OUT.csv]     (default 2 s; about a minute)
# Target: every ratio within 1.1, or within 0.2 s of the limit, whichever is more.
set -euo pipefail
cd "$(dirname "$0")/../.."
limit=${1:-2}
out=${2:-bench/results/limits/overrun.csv}
termes=build/release/apps/termes/termes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$out")"

"$termes" generate random-buildable --size 1000 --seed 1 --witness "$work/witness.json" \
  >"$work/random-1000.txt"
"$termes" generate terrain --size 1000 --holes 0.01 --seed 1 >"$work/terrain-1000.txt"
"$termes" generate random-buildable --size 2000 --seed 1 --witness "$work/witness-2000.json" \
  >"$work/random-2000.txt"

echo "command,structure,limit_s,seconds,ratio,exit_status" >"$out"
measure() {  # structure label, then the command
  local label=$1 start end code=0
  shift
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || code=$?
  end=$(date +%s.%N)
  local seconds ratio name=$2
  [ "${4:-}" = "--compiler" ] && name="$2 --compiler $5"
  seconds=$(echo "$end - $start" | bc)
  ratio=$(echo "scale=3; $seconds / $limit" | bc)
  printf '%s,%s,%s,%.3f,%s,%s\n' "$name" "$label" "$limit" "$seconds" "$ratio" "$code" |
    tee -a "$out"
}
for compiler in exact sat bfd-planar bfd bfd0 edge-csp location-csp; do
  for structure in random-1000 terrain-1000; do
    measure "$structure" "$termes" compile "$work/$structure.txt" --compiler "$compiler" \
      --time-limit "$limit" --quiet
  done
done
measure random-1000 "$termes" render "$work/random-1000.txt" --compiler bfd0 \
  --time-limit "$limit" --quiet
measure random-2000 "$termes" optimize "$work/random-2000.txt" "$work/witness-2000.json" \
  --method gradient --time-limit "$limit" --quiet --output "$work/optimised.json"
# Reading and writing 4 x 10^6 locations take about 3 s each, more than a 2 s limit: the same
# command with five times the limit shows the limit holding once there is time to optimise.
long_limit=$(echo "$limit * 5" | bc)
measure_with_limit() {  # like measure, with another limit
  local saved=$limit
  limit=$1
  shift
  measure "$@"
  limit=$saved
}
measure_with_limit "$long_limit" random-2000 "$termes" optimize "$work/random-2000.txt" \
  "$work/witness-2000.json" --method gradient --time-limit "$long_limit" --quiet \
  --output "$work/optimised.json"
measure random-1000 "$termes" simulate "$work/random-1000.txt" "$work/witness.json" \
  --time-limit "$limit" --quiet
