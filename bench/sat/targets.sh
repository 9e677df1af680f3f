#!/usr/bin/env bash
# The performance targets of the sat compiler and of exact on terrain (docs/results.md, "sat"):
# termes-bench runs every structure in a process of its own and records its peak memory.
#   bench/sat/targets.sh [OUT_DIR]      (default bench/results/sat; about 50 minutes on 2 cores)
# The measurements of the encoding variants and of the CSP models' face constraints follow.
set -euo pipefail
cd "$(dirname "$0")/../.."
bench=build/release/apps/termes-bench/termes-bench
out=${1:-bench/results/sat}
mkdir -p "$out"
run() { "$bench" --quiet --keep-going "$@"; }

# Terrain at 100, 200 and 300: every structure decided? The slowest?
for holes in 0.01 0.03 0.06 0.125; do
  run --compiler sat,exact --family terrain --holes "$holes" --sizes 100,200,300 --runs 10 \
      --time-limit 60 --csv "$out/terrain-$holes.csv"
done
# 1000 x 1000: terrain, and sat alone on the Fig. 4 families (memory per location).
run --compiler sat,exact --family terrain --holes 0.03 --sizes 1000 --runs 3 --time-limit 300 \
    --csv "$out/terrain-1000.csv"
run --compiler sat --family flat,random-buildable,random-unbuildable --sizes 1000 --runs 3 \
    --time-limit 300 --csv "$out/sat-fig4-1000.csv"

# The encoding's variants on the structures that are hard for it (few holes, 150 x 150).
for variant in rectangles=deferred rectangles=off rectangles=at-once implied=switches \
               implied=none implied=both-ways implied=large-faces implied=traversable-faces \
               blocks=on phases=none configuration=default configuration=unsat; do
  run --compiler sat --family terrain --holes 0.01 --sizes 150 --runs 10 --time-limit 60 \
      --set "$variant" --csv "$out/variant-${variant//=/-}.csv"
done

# The CSP models with the face constraints instead of the cycle check.
for acyclicity in cycle-check faces; do
  run --compiler edge-csp,location-csp --family flat --sizes 10,32,100,316 --runs 3 \
      --time-limit 60 --set acyclicity=$acyclicity --csv "$out/csp-flat-$acyclicity.csv"
  run --compiler edge-csp,location-csp --family terrain --holes 0.05 --sizes 10,16,24,32 \
      --runs 5 --time-limit 10 --set acyclicity=$acyclicity --csv "$out/csp-terrain-$acyclicity.csv"
done
