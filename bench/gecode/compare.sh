#!/usr/bin/env bash
# Side-by-side comparison of the TERMES CSP engine (csp-examples) with Gecode 6.2 on the same
# model: binary constraints, forward checking, smallest domain first with lowest-index ties,
# ascending values, all solutions. Gecode is used only here, it is not a dependency of the
# project: if libgecode-dev is missing the script installs it with apt-get.
#
# Usage: bench/gecode/compare.sh PROBLEM [--runs K] [--csp-examples PATH] [problem options]
#   nqueens [--n N]          N-Queens, 3 binary constraints per pair of rows (default N = 12)
#   colouring [--queens N] [--graph FILE] [--colours K]
#                            graph colouring, one disequality per edge; the graph is the
#                            N x N queen graph (cells, joined when a queen attacks; default
#                            N = 6, generated here) or a DIMACS edge FILE; K colours
#                            (default: N, or 3 with --graph)
#   --runs K                 repetitions of each program, alternating (default 7); medians
#   --csp-examples PATH      the csp-examples binary (default: build/release/apps/csp-examples/
#                            csp-examples, built with the release preset if missing)
# Exit status: 0 when both report the same node and failure counts and the engine's median
# time is at most Gecode's; 1 otherwise; 2 on bad usage.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
usage() { echo "compare.sh: $1 (see --help)" >&2; exit 2; }
[[ $# -ge 1 ]] || usage "missing PROBLEM (nqueens or colouring)"
problem="$1"
shift
case "$problem" in
  nqueens|colouring) ;;
  -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) usage "unknown PROBLEM '$problem' (expected nqueens or colouring)" ;;
esac
n=""
graph=""
colours=""
runs=7
engine=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --n) [[ "$problem" == nqueens ]] || usage "--n is for nqueens"; n="${2:?--n needs a value}"; shift 2 ;;
    --queens) [[ "$problem" == colouring ]] || usage "--queens is for colouring"; n="${2:?--queens needs a value}"; shift 2 ;;
    --graph) [[ "$problem" == colouring ]] || usage "--graph is for colouring"; graph="${2:?--graph needs a file}"; shift 2 ;;
    --colours) [[ "$problem" == colouring ]] || usage "--colours is for colouring"; colours="${2:?--colours needs a value}"; shift 2 ;;
    --runs) runs="${2:?--runs needs a value}"; shift 2 ;;
    --csp-examples) engine="${2:?--csp-examples needs a path}"; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage "unknown argument '$1'" ;;
  esac
done
is_count() { [[ "$1" =~ ^[0-9]+$ && "$1" -ge "$2" && "$1" -le "$3" ]]; }
is_count "$runs" 1 1000000 || usage "--runs must be a positive integer, got '$runs'"

# 1. Gecode (development package), installed on demand.
if ! dpkg-query -W -f='${Status}' libgecode-dev 2>/dev/null | grep -q "install ok installed"; then
  echo "libgecode-dev is not installed: installing it with apt-get (only this comparison needs it)"
  sudo_prefix=""
  [[ "$(id -u)" -ne 0 ]] && sudo_prefix="sudo"
  $sudo_prefix apt-get update -q
  $sudo_prefix apt-get install -y -q libgecode-dev
fi
gecode_version="$(dpkg-query -W -f='${Version}' libgecode-dev)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# 2. The problem: the Gecode model (compiled outside the CMake build) and the engine's arguments.
if [[ "$problem" == nqueens ]]; then
  n="${n:-12}"
  is_count "$n" 1 64 || usage "--n must be an integer in 1..64, got '$n'"
  g++ -O2 -std=c++17 -I"$here" "$here/nqueens-gecode.cpp" -o "$work/gecode" \
      -lgecodesearch -lgecodeminimodel -lgecodeint -lgecodekernel -lgecodesupport
  gecode_arguments=("$n")
  engine_arguments=(nqueens "$n")
  title="N-Queens N=$n"
else
  if [[ -z "$graph" ]]; then
    n="${n:-6}"
    is_count "$n" 1 30 || usage "--queens must be an integer in 1..30, got '$n'"
    graph="$work/queen$n.col"
    # The queen graph in DIMACS edge format: vertex r*N+c+1 for cell (r, c).
    awk -v n="$n" 'BEGIN {
      m = 0
      for (a = 0; a < n * n; a++) for (b = a + 1; b < n * n; b++) {
        ra = int(a / n); ca = a % n; rb = int(b / n); cb = b % n
        if (ra == rb || ca == cb || ra - ca == rb - cb || ra + ca == rb + cb) e[m++] = (a + 1) " " (b + 1)
      }
      print "c queen graph " n " x " n; print "p edge " n * n " " m
      for (i = 0; i < m; i++) print "e " e[i]
    }' >"$graph"
    colours="${colours:-$n}"
    title="colouring of the ${n} x ${n} queen graph"
  else
    [[ -z "$n" ]] || usage "--queens and --graph exclude each other"
    [[ -r "$graph" ]] || usage "--graph: cannot read '$graph'"
    colours="${colours:-3}"
    title="colouring of $graph"
  fi
  is_count "$colours" 1 1000000 || usage "--colours must be a positive integer, got '$colours'"
  title="$title with $colours colours"
  g++ -O2 -std=c++17 -I"$here" "$here/colouring-gecode.cpp" -o "$work/gecode" \
      -lgecodesearch -lgecodeint -lgecodekernel -lgecodesupport
  gecode_arguments=("$graph" "$colours")
  engine_arguments=(colouring "$graph" --colours "$colours")
fi
gecode="$work/gecode"
engine_arguments+=(--all --ordering mrv --propagation fc --quiet)

# 3. The engine.
if [[ -z "$engine" ]]; then
  engine="$repo/build/release/apps/csp-examples/csp-examples"
  if [[ ! -x "$engine" ]]; then
    echo "building csp-examples with the release preset (build/release)"
    (cd "$repo" && cmake --preset release >/dev/null && cmake --build --preset release --target csp-examples -j2 >/dev/null)
  fi
fi
[[ -x "$engine" ]] || usage "csp-examples not found or not executable at '$engine'"

# 4. Alternating runs; each program prints "solutions=K nodes=A failures=B seconds=T" last
# (its own timing of model construction and search). The wall time of the whole process
# (start-up and library loading included) is measured too.
field() { tail -n 1 <<<"$1" | tr ' ' '\n' | sed -n "s/^$2=//p"; }
median() { sort -g | awk '{v[NR]=$1} END {if (NR%2) print v[(NR+1)/2]; else printf "%.6f\n", (v[NR/2]+v[NR/2+1])/2}'; }

echo "$title, all solutions: binary constraints, forward checking, smallest domain first"
echo "(lowest index on ties), ascending values; $runs alternating runs of each program"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "gecode: Gecode $gecode_version ($(basename "$gecode") ${gecode_arguments[*]})"
echo "engine: $engine ${engine_arguments[*]}"
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.6f", b - a}'; }
printf '%4s %12s %12s %14s %14s\n' run gecode_s engine_s gecode_wall_s engine_wall_s
gecode_times=()
engine_times=()
gecode_walls=()
engine_walls=()
for ((run = 1; run <= runs; ++run)); do
  start="$(now)"
  gecode_out="$("$gecode" "${gecode_arguments[@]}")"
  middle="$(now)"
  # Exit status 1 is the engine's "no solution" (a proof of unsatisfiability), not an error.
  engine_status=0
  engine_out="$("$engine" "${engine_arguments[@]}")" || engine_status=$?
  end="$(now)"
  if [[ "$engine_status" -gt 1 ]]; then
    echo "compare.sh: the engine failed with exit status $engine_status" >&2; exit 2
  fi
  gecode_times+=("$(field "$gecode_out" seconds)")
  engine_times+=("$(field "$engine_out" seconds)")
  gecode_walls+=("$(elapsed "$start" "$middle")")
  engine_walls+=("$(elapsed "$middle" "$end")")
  printf '%4d %12s %12s %14s %14s\n' "$run" "${gecode_times[-1]}" "${engine_times[-1]}" \
    "${gecode_walls[-1]}" "${engine_walls[-1]}"
done

gecode_median="$(printf '%s\n' "${gecode_times[@]}" | median)"
engine_median="$(printf '%s\n' "${engine_times[@]}" | median)"
gecode_wall_median="$(printf '%s\n' "${gecode_walls[@]}" | median)"
engine_wall_median="$(printf '%s\n' "${engine_walls[@]}" | median)"
for who in gecode engine; do
  out_var="${who}_out"
  median_var="${who}_median"
  wall_var="${who}_wall_median"
  printf '%s: solutions=%s nodes=%s failures=%s median_seconds=%s median_wall_seconds=%s\n' \
    "$who" "$(field "${!out_var}" solutions)" "$(field "${!out_var}" nodes)" \
    "$(field "${!out_var}" failures)" "${!median_var}" "${!wall_var}"
done
same_counts=no
if [[ "$(field "$gecode_out" nodes)" == "$(field "$engine_out" nodes)" &&
      "$(field "$gecode_out" failures)" == "$(field "$engine_out" failures)" ]]; then
  same_counts=yes
fi
ratio="$(awk -v e="$engine_median" -v g="$gecode_median" 'BEGIN {printf "%.3f", (g > 0 ? e / g : 0)}')"
echo "same node and failure counts: $same_counts; median time engine/gecode: $ratio"
if [[ "$same_counts" == yes ]] && awk -v e="$engine_median" -v g="$gecode_median" 'BEGIN {exit !(e <= g)}'; then
  exit 0
fi
exit 1
