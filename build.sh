#!/usr/bin/env bash
# The one entry point on a fresh Debian 12 machine (as root, or with sudo):
#   ./build.sh example   install what is missing, build, compile the bundled example, draw its map
#   ./build.sh test      install what is missing, build, run the whole test suite through ctest
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages the project needs (build tools, libraries, gnuplot for the plots).
packages=(build-essential cmake libboost-graph-dev libeigen3-dev catch2 libfmt-dev libcli11-dev
          nlohmann-json3-dev libnlopt-cxx-dev libcadical-dev gnuplot-nox)

install_missing() {
  local missing=()
  for package in "${packages[@]}"; do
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

build() {
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$(nproc)"
}

case "${1:-}" in
  example)
    install_missing
    build
    # The bundled example: buildable, yet breadth-first disassembly gets stuck on it; the exact
    # compiler (the default) finds its map. The picture goes to stdout, the validation line to
    # stderr.
    build/release/apps/termes/termes compile docs/examples/developers.txt --format ascii
    ;;
  test)
    install_missing
    build
    ctest --preset release
    ;;
  *)
    echo "usage: ./build.sh example | test" >&2
    exit 2
    ;;
esac
