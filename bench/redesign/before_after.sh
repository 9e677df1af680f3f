#!/usr/bin/env bash
# The same commands with two builds, interleaved (old, new, old, new, ...), so that both see
# the same machine load: the check that a change of structure (no change of behaviour) kept the
# figures of docs/results.md within noise. Prints and writes per command the median wall time
# and peak memory of each build and their ratio new/old.
#   bench/redesign/before_after.sh OLD_BUILD NEW_BUILD [RUNS] > results.csv
# OLD_BUILD and NEW_BUILD are release build folders (build/release of two checkouts).
set -euo pipefail
old="$1" new="$2" runs="${3:-5}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
termes="apps/termes/termes"

# The structures, written once by the new build (generation is deterministic).
"$new/$termes" generate flat --size 1000 --output "$work/flat1000.txt"
"$new/$termes" generate random-buildable --size 1000 --seed 1 --output "$work/random1000.txt"
for seed in 1 2 3; do
  "$new/$termes" generate terrain --size 200 --holes 0.03 --seed "$seed" --output "$work/terrain200-$seed.txt"
done
"$new/$termes" generate random-buildable --size 30 --seed 2 --output "$work/random30.txt"
"$new/$termes" compile "$work/random1000.txt" --compiler bfd-planar --output "$work/random1000.json" 2>/dev/null
"$new/$termes" compile "$work/random30.txt" --output "$work/random30.json" 2>/dev/null
"$new/$termes" generate random-buildable --size 12 --seed 2 --output "$work/random12.txt"
"$new/$termes" compile "$work/random12.txt" --output "$work/random12.json" 2>/dev/null

# name|command run inside a build folder ({} is the build folder)
cases=(
  "validate random 1000^2|{}/$termes validate $work/random1000.txt $work/random1000.json"
  "bfd-planar flat 1000^2|{}/$termes compile $work/flat1000.txt --compiler bfd-planar --output /dev/null"
  "bfd flat 1000^2|{}/$termes compile $work/flat1000.txt --compiler bfd --output /dev/null"
  "exact flat 1000^2|{}/$termes compile $work/flat1000.txt --output /dev/null"
  "exact random 1000^2|{}/$termes compile $work/random1000.txt --output /dev/null"
  "sat terrain 200^2 seed 1|{}/$termes compile $work/terrain200-1.txt --compiler sat --output /dev/null"
  "exact terrain 200^2 seed 2|{}/$termes compile $work/terrain200-2.txt --output /dev/null"
  "exact terrain 200^2 seed 3|{}/$termes compile $work/terrain200-3.txt --output /dev/null"
  "edge-csp random 30^2|{}/$termes compile $work/random30.txt --compiler edge-csp --output /dev/null"
  "location-csp random 30^2|{}/$termes compile $work/random30.txt --compiler location-csp --output /dev/null"
  "optimize random 30^2|{}/$termes optimize $work/random30.txt $work/random30.json --output /dev/null"
  "simulate random 12^2, 10 runs|{}/$termes simulate $work/random12.txt $work/random12.json --runs 10"
  "nqueens 12 all|{}/apps/csp-examples/csp-examples nqueens 12 --all"
)

# run BUILD COMMAND: prints "seconds kib" of one run (exit statuses 10 and 11 are answers).
run() {
  local command="${2//\{\}/$1}"
  /usr/bin/time -f "%e %M" -o "$work/time" bash -c "$command >/dev/null 2>&1 || [ \$? -ge 10 ]"
  cat "$work/time"
}
median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }

echo "case,old_seconds,new_seconds,time_ratio,old_peak_kib,new_peak_kib,memory_ratio"
for entry in "${cases[@]}"; do
  name="${entry%%|*}" command="${entry#*|}"
  : >"$work/old" ; : >"$work/new"
  for ((r = 0; r < runs; ++r)); do
    run "$old" "$command" >>"$work/old"
    run "$new" "$command" >>"$work/new"
  done
  os=$(cut -d' ' -f1 "$work/old" | median) ns=$(cut -d' ' -f1 "$work/new" | median)
  om=$(cut -d' ' -f2 "$work/old" | median) nm=$(cut -d' ' -f2 "$work/new" | median)
  awk -v n="$name" -v os="$os" -v ns="$ns" -v om="$om" -v nm="$nm" 'BEGIN {
    printf "%s,%.3f,%.3f,%.3f,%d,%d,%.3f\n", n, os, ns, (os > 0 ? ns / os : 1), om, nm, nm / om }'
done
