#!/usr/bin/env bash
# Fig. 4 beyond the quick experiment, with two builds: every series of the compilers that run
# breadth-first disassembly (exact, bfd-planar, bfd) on the four families at 316 x 316,
# 562 x 562 and 1000 x 1000, the old build's series and the new build's alternating ROUNDS times
# (so both see the same machine load), RUNS runs per series (run r: seed r). Writes every run
# as CSV (termes-bench's columns after `build,round`) and prints per compiler, family and size the
# median compile time of each build and their ratio new/old.
#   bench/redesign/fig4_large.sh OLD_BUILD NEW_BUILD [ROUNDS] [RUNS] > runs.csv 2> medians.txt
# OLD_BUILD and NEW_BUILD are release build folders (build/release of two checkouts).
set -euo pipefail
old="$1" new="$2" rounds="${3:-5}" runs="${4:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
bench="apps/termes-bench/termes-bench"

echo "build,round,compiler,family,size,locations,bricks,run,seed,status,seconds,peak_rss_kb"
for compiler in exact bfd-planar bfd; do
  for family in flat random-buildable random-unbuildable rafts; do
    for ((round = 1; round <= rounds; ++round)); do
      for build in old new; do
        folder="$old"
        [ "$build" = new ] && folder="$new"
        "$folder/$bench" --compiler "$compiler" --family "$family" --sizes 316,562,1000 \
          --runs "$runs" --time-limit 300 --csv "$work/series.csv" >/dev/null 2>&1
        tail -n +2 "$work/series.csv" | sed "s/^/$build,$round,/"
      done
    done
  done
done | tee "$work/all.csv"

# Medians per (compiler, family, size) and build, over every round and run.
awk -F, '
  { key = $3 "," $4 "," $5; t[key "," $1] = t[key "," $1] " " $11; keys[key] = 1 }
  function median(list,   v, n, i, j, x) {
    n = split(list, v, " ")
    for (i = 2; i <= n; ++i) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; --j) {
      x = v[j]; v[j] = v[j - 1]; v[j - 1] = x
    }
    return (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
  }
  END {
    print "compiler,family,size,old_median_s,new_median_s,new/old" > "/dev/stderr"
    for (key in keys) {
      o = median(t[key ",old"]); n = median(t[key ",new"])
      printf "%s,%.4f,%.4f,%.3f\n", key, o, n, (o > 0 ? n / o : 1) > "/dev/stderr"
    }
  }' "$work/all.csv"
