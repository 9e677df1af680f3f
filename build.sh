#!/usr/bin/env bash
# The one entry point on a fresh Debian 12 machine (as root, or with sudo):
#   ./build.sh example   install what is missing, build, compile the bundled example, draw its map
#   ./build.sh test      install what is missing, build, run the whole test suite through ctest
#   ./build.sh sanitizers  also install clang; the test suite under AddressSanitizer and
#                        UndefinedBehaviorSanitizer (asan preset), then every libFuzzer harness of
#                        tests/fuzz over its committed corpus and briefly beyond (fuzz preset)
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages the project needs (build tools, Ninja being the generator of the presets,
# libraries, gnuplot for the plots, pybind11 with Debian's python3, numpy, networkx and pytest
# for the Python module of python/, rsvg-convert for `termes render --output FILE.png`, and
# Chromium, in which the browser test checks the replay page and the isometric pictures
# (docs/visual.md), and clang-format, whose test checks the layout of .clang-format; python3-venv
# for the test of `pip install ./python`, help2man for the man pages and dpkg-dev for the
# Debian packages of `cpack -G DEB` (packaging/); munge and Slurm, on which a test runs the
# fig4 job array (tests/slurm).
packages=(build-essential cmake ninja-build libboost-graph-dev libeigen3-dev catch2 libfmt-dev libcli11-dev
          nlohmann-json3-dev libnlopt-cxx-dev libcadical-dev libmimalloc-dev gnuplot-nox
          pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-networkx
          librsvg2-bin chromium clang-format python3-venv help2man dpkg-dev
          munge slurmctld slurmd slurm-client)

# What ./build.sh sanitizers needs on top: clang++ with libFuzzer and the sanitizer runtimes,
# llvm-symbolizer for readable stack traces, and lld, the linker of the asan and fuzz presets
# (faster than GNU ld on their large instrumented programs).
sanitizer_packages=(clang libclang-rt-14-dev llvm-14 lld)

# install_missing PACKAGE...: installs those of the packages that are not installed yet.
install_missing() {
  local missing=()
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return
  echo "build.sh: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

# configure PRESET: cmake --preset PRESET. A build folder configured before the presets chose
# Ninja (Unix Makefiles) cannot switch generators in place; its cache is dropped first.
configure() {
  local cache="build/$1/CMakeCache.txt"
  if [ -f "$cache" ] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" "$cache"; then
    echo "build.sh: build/$1 was configured for another generator; configuring it afresh for Ninja"
    rm -rf "$cache" "build/$1/CMakeFiles"
  fi
  cmake --preset "$1" >/dev/null
}

build() {
  configure release
  cmake --build --preset release -j "$(nproc)"
}

# Every harness of tests/fuzz: first each committed input once (the regression inputs), then
# fuzzing from the corpus for FUZZ_SECONDS (default 20) seconds. New inputs go to a scratch
# folder, never into the committed corpus; a finding stops with a non-zero status and leaves
# the input under build/fuzz/findings/HARNESS/.
run_fuzzers() {
  local seconds="${FUZZ_SECONDS:-20}" passed=0
  local symbolizer=/usr/bin/llvm-symbolizer-14
  [ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  for corpus in tests/fuzz/corpus/*/; do
    local harness
    harness="$(basename "$corpus")"
    local binary="build/fuzz/tests/fuzz/fuzz_$harness"
    local findings="build/fuzz/findings/$harness"
    local scratch="build/fuzz/scratch/$harness"
    local dictionary=()
    case "$harness" in
      structure_text) dictionary=(-dict=tests/fuzz/structure_text.dict) ;;
      map_json | probabilities) dictionary=(-dict=tests/fuzz/map_json.dict) ;;
    esac
    rm -rf "$scratch"
    mkdir -p "$findings" "$scratch"
    local log="build/fuzz/findings/$harness.log"
    echo "build.sh: fuzz_$harness: $(ls "$corpus" | wc -l) committed inputs once, then fuzzing for $seconds s"
    if ! "$binary" -artifact_prefix="$findings/" "$corpus"* >"$log" 2>&1 ||
       ! "$binary" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
           -print_final_stats=1 -artifact_prefix="$findings/" "${dictionary[@]}" \
           "$scratch" "$corpus" >>"$log" 2>&1; then
      tail -n 60 "$log"
      echo "build.sh: fuzz_$harness found a problem; the input is in $findings/, the log $log" >&2
      return 1
    fi
    grep -E "^#[0-9]+[[:space:]]+DONE|^stat::number_of_executed_units" "$log" | sed "s/^/  /"
    passed=$((passed + 1))
  done
  echo "fuzz: $passed passed, 0 failed"
}

case "${1:-}" in
  example)
    install_missing "${packages[@]}"
    build
    # The bundled example: buildable, yet breadth-first disassembly gets stuck on it; the exact
    # compiler (the default) finds its map. The picture goes to stdout, the validation line to
    # stderr.
    build/release/apps/termes/termes compile docs/examples/developers.txt --format ascii
    ;;
  test)
    install_missing "${packages[@]}"
    build
    ctest --preset release
    ;;
  sanitizers)
    install_missing "${packages[@]}" "${sanitizer_packages[@]}"
    configure asan
    cmake --build --preset asan -j "$(nproc)"
    ctest --preset asan
    configure fuzz
    cmake --build --preset fuzz -j "$(nproc)"
    run_fuzzers
    ;;
  *)
    echo "usage: ./build.sh example | test | sanitizers" >&2
    exit 2
    ;;
esac
