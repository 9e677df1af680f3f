#!/usr/bin/env bash
# How far past --time-limit `termes repair` runs (docs/results.md, "Repair"): the whole process's
# wall time against the limit, on structures that no repair finishes within it.
#   bench/repair/overrun.sh [OUT.csv]     (about a minute)
# Target: within 10% of the limit, or within 0.2 s, whichever is more.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-bench/results/repair/overrun.csv}
termes=build/release/apps/termes/termes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$termes" generate terrain --size 150 --holes 0.1 --seed 2 >"$work/terrain-150.txt"
"$termes" generate terrain --size 1000 --holes 0.01 --seed 1 >"$work/terrain-1000.txt"
echo "structure,limit_s,seconds,ratio,exit_status" >"$out"
for structure in terrain-150 terrain-1000; do
  for limit in 0.5 1 2 5; do
    code=0
    start=$(date +%s.%N)
    "$termes" repair "$work/$structure.txt" --time-limit "$limit" --quiet >/dev/null 2>&1 || code=$?
    end=$(date +%s.%N)
    seconds=$(echo "$end - $start" | bc)
    echo "$structure,$limit,$seconds,$(echo "scale=3; $seconds / $limit" | bc),$code" | tee -a "$out"
  done
done
