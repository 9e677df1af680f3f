#!/usr/bin/env bash
# sat before and after the start-rectangle clauses (and CaDiCaL's "sat" configuration and later
# first reduction that came with them), on the terrain that was slowest for it: 200 x 200 with
# holes 0.01 and 0.03 and 300 x 300 with holes 0.01, seeds 1-10 each, old and new alternating
# per structure (docs/results.md, "sat"):
#   bench/sat/rectangles.sh OLD_TERMES [OUT.csv]
# OLD_TERMES is a termes binary built from 93a9798 (the commit before the clauses). The
# structures come from this checkout's generator; each run has a 90 s limit.
set -euo pipefail
cd "$(dirname "$0")/../.."
old=$1
out=${2:-bench/results/sat/rectangles-before-after.csv}
new=build/release/apps/termes/termes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The first line of `termes compile --compiler sat` on stderr: "sat: VERDICT (...) in S s, N nodes".
run() {
  local line
  line=$("$1" compile "$2" --compiler sat --explain-seconds 0 --time-limit 90 2>&1 >/dev/null | head -1)
  printf '%s,%s,%s' "$(echo "$line" | awk '{print $2}')" \
    "$(echo "$line" | grep -o 'in [0-9.]* s' | awk '{print $2}')" \
    "$(echo "$line" | grep -o '[0-9]* nodes' | awk '{print $1}')"
}

echo "size,holes,seed,old_status,old_seconds,old_conflicts,new_status,new_seconds,new_conflicts" >"$out"
for case in "200 0.01" "200 0.03" "300 0.01"; do
  read -r size holes <<<"$case"
  for seed in $(seq 1 10); do
    file=$work/terrain-$size-$holes-$seed.txt
    "$new" generate terrain --size "$size" --holes "$holes" --seed "$seed" --output "$file"
    echo "$size,$holes,$seed,$(run "$old" "$file"),$(run "$new" "$file")" >>"$out"
  done
done
