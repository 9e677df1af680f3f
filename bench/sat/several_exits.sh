#!/usr/bin/env bash
# What designers draw (docs/results.md, "Several exits, any start, castles"): exact on terrain with
# k = 1-4 exits at random border cells where an exit can be and the start in the corner or on the
# border, at sizes 60, 150 and 300 and hole densities 0.01, 0.03 and 0.06, RUNS structures per
# cell (seeds 1..RUNS); then castles. termes-bench runs every structure in a process of its own;
# the summary lists per cell the outcomes, the median and the slowest.
#   bench/sat/several_exits.sh [RUNS] [OUT_DIR] [SIZES]   (default 100, bench/results/exits, 60,150,300)
# About 3 hours with 100 runs on 2 idle cores (most of it the 300 x 300 cells).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-100}
out=${2:-bench/results/exits}
sizes=${3:-60,150,300}
bench=build/release/apps/termes-bench/termes-bench
mkdir -p "$out"
run() { "$bench" --quiet --keep-going --compiler exact --time-limit 60 --runs "$runs" "$@"; }

for start in corner border; do
  for k in 1 2 3 4; do
    for holes in 0.01 0.03 0.06; do
      run --family terrain --start "$start" --exits "$k" --holes "$holes" --sizes "$sizes" \
          --csv "$out/terrain-$start-k$k-$holes.csv"
    done
  done
done
for bridges in 0 1 2 3; do
  run --family castle --start border --bridges "$bridges" --sizes 30,60,150 \
      --csv "$out/castle-b$bridges.csv"
done

# One line per cell and size: the outcomes, the median and the slowest run.
summary=$out/summary.txt
{
  printf '%-36s %5s %5s %8s %8s %8s\n' cell size runs decided median_s slowest_s
  for csv in "$out"/*.csv; do
    tail -n +2 "$csv" | awk -F, -v cell="$(basename "$csv" .csv)" '
      { n[$3]++; t[$3, n[$3]] = $9; if ($8 == "map" || $8 == "unbuildable") d[$3]++ }
      END {
        for (s in n) {
          m = n[s]
          for (i = 1; i <= m; i++) a[i] = t[s, i]
          for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] < a[i]) { x = a[i]; a[i] = a[j]; a[j] = x }
          median = m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
          printf "%-36s %5d %5d %8d %8.3f %8.3f\n", cell, s, m, d[s], median, a[m]
        }
      }' | sort -k2,2n
  done
} >"$summary"
cat "$summary"
