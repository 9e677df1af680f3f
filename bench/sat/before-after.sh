#!/usr/bin/env bash
# exact before and after the face encoding, on 60 terrain structures (16 x 16 to 200 x 200, hole
# densities 0.01 to 0.125 in turn), each with a 10 s limit (docs/results.md, "sat"):
#   bench/sat/before-after.sh OLD_TERMES [OUT.csv]
# OLD_TERMES is a termes binary built from a commit before the sat compiler (for example 81abe3b:
# git worktree add /tmp/old 81abe3b && cmake -S /tmp/old -B /tmp/old/build -DCMAKE_BUILD_TYPE=Release
# && cmake --build /tmp/old/build -j2). The structures come from this checkout's generator.
set -euo pipefail
cd "$(dirname "$0")/../.."
old=$1
out=${2:-bench/results/sat/before-after-10s.csv}
new=build/release/apps/termes/termes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Exit status of termes compile -> the word termes-bench uses.
status_of() { case $1 in 0) echo map ;; 10) echo unbuildable ;; *) echo undecided ;; esac; }
# Runs a compile; prints "status,seconds".
timed() {
  local start end code=0
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || code=$?
  end=$(date +%s.%N)
  printf '%s,%.3f\n' "$(status_of $code)" "$(echo "$end - $start" | bc)"
}

echo "size,holes,seed,locations,old_status,old_seconds,new_status,new_seconds,new_sat_seconds" >"$out"
densities=(0.01 0.03 0.06 0.125)
for size in 16 32 64 100 150 200; do
  for seed in $(seq 1 10); do
    holes=${densities[$(((seed - 1) % 4))]}
    file=$work/terrain-$size-$seed.txt
    "$new" generate terrain --size "$size" --holes "$holes" --seed "$seed" >"$file"
    locations=$(awk '!/^#/ { for (i = 1; i <= NF; i++) if ($i + 0 > 0) n++ } END { print n }' "$file")
    old_result=$(timed "$old" compile "$file" --time-limit 10)
    new_result=$(timed "$new" compile "$file" --time-limit 10)
    sat_result=$(timed "$new" compile "$file" --compiler sat --time-limit 10)
    echo "$size,$holes,$seed,$locations,$old_result,$new_result,${sat_result#*,}" >>"$out"
  done
done
