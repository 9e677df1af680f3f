#!/usr/bin/env bash
# termes repair with and without --allow-remove on the same unbuildable structures: the number
# of changes and the seconds of each (docs/results.md, "Repair").
#   bench/repair/allow-remove.sh [OUT.csv]     (about a minute on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
termes=build/release/apps/termes/termes
out=${1:-bench/results/repair/allow-remove.csv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "family,size,seed,direction,changes_heights,seconds_heights,changes_remove,seconds_remove,removals" >"$out"
# repair_both FAMILY SIZE SEED DIRECTION [GENERATOR OPTIONS...]: one row, if the structure is unbuildable.
repair_both() {
  local family=$1 size=$2 seed=$3 direction=$4
  shift 4
  "$termes" generate "$family" --size "$size" --seed "$seed" "$@" >"$work/s.txt"
  local status=0
  "$termes" compile "$work/s.txt" --explain-seconds 0 --output /dev/null 2>/dev/null || status=$?
  [ "$status" = 10 ] || return 0
  local heights removed
  heights=$("$termes" repair "$work/s.txt" --changes "$direction" --statistics --time-limit 30 \
              --output /dev/null 2>&1 || true)
  removed=$("$termes" repair "$work/s.txt" --changes "$direction" --allow-remove --statistics \
              --time-limit 30 --output /dev/null 2>&1 || true)
  count() { grep -c '): ' <<<"$1" || true; }
  seconds() { awk '/^seconds:/ {print $2}' <<<"$1"; }
  echo "$family,$size,$seed,$direction,$(count "$heights"),$(seconds "$heights"),$(count "$removed"),$(seconds "$removed"),$(grep -c -- ' -> 0$' <<<"$removed" || true)" >>"$out"
}
for seed in $(seq 1 10); do
  for direction in any raise; do
    repair_both random-unbuildable 10 "$seed" "$direction"
    repair_both random-unbuildable 20 "$seed" "$direction"
    repair_both terrain 30 "$seed" "$direction" --holes 0.2
  done
done
