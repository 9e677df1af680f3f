#!/usr/bin/env bash
# glibc's malloc against mimalloc (TERMES_MIMALLOC, the default) for sat at 10^6 locations, in
# one run, interleaved: the same termes-bench built with -DTERMES_MIMALLOC=OFF, once as it is
# and once with mimalloc preloaded (the same library the default build links).
#   cmake -S . -B build/glibc -DTERMES_MIMALLOC=OFF -DTERMES_PYTHON=OFF && cmake --build build/glibc
#   bench/sat/allocator.sh build/glibc [OUT.csv]      (about 5 minutes on 2 cores)
# Then also terrain 100 and 200 (holes 0.06) with sat and exact, for the time at small sizes.
set -euo pipefail
cd "$(dirname "$0")/../.."
bench=${1:?usage: bench/sat/allocator.sh GLIBC_BUILD_DIR [OUT.csv]}/apps/termes-bench/termes-bench
out=${2:-bench/results/sat/allocator.csv}
mimalloc=/usr/lib/x86_64-linux-gnu/libmimalloc.so.2
echo "allocator,compiler,family,size,locations,bricks,run,seed,status,seconds,peak_rss_kb" >"$out"
measure() {  # ALLOCATOR, then termes-bench options
  local allocator=$1 preload=""
  shift
  [ "$allocator" = mimalloc ] && preload=$mimalloc
  LD_PRELOAD=$preload "$bench" --quiet "$@" | grep -v '^compiler,' | sed "s/^/$allocator,/" >>"$out"
}
for family in flat random-buildable "terrain --holes 0.03"; do
  for allocator in glibc mimalloc; do
    # shellcheck disable=SC2086  # the family may carry its --holes
    measure "$allocator" --compiler sat --family $family --sizes 1000 --runs 3 --no-warm-up
  done
done
for allocator in glibc mimalloc; do
  measure "$allocator" --compiler sat,exact --family terrain --holes 0.06 --sizes 100,200 --runs 5
done
