#!/usr/bin/env bash
# The N-Queens comparison with Gecode: bench/gecode/compare.sh nqueens (see its --help).
# Usage: bench/gecode/compare-nqueens.sh [--n N] [--runs K] [--csp-examples PATH]
exec "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/compare.sh" nqueens "$@"
