// N-Queens on Gecode 6.2, used only by compare.sh to compare the TERMES CSP engine
// (csp/) with Gecode on the same model. Not part of the CMake build.
//
// Model: one variable per row, value = column; for every pair of rows i < j three binary
// disequalities q[i] != q[j], q[i] + i != q[j] + j, q[i] - i != q[j] - j (each one a two-variable
// linear propagator that wakes when a variable is assigned, i.e. forward checking).
// Branching: smallest domain first, ties broken by the lowest index (INT_VAR_SIZE_MIN), values
// ascending (INT_VAL_MIN). Search: depth-first, all solutions.
//
// Usage: nqueens-gecode N
// Prints: solutions=K nodes=A failures=B seconds=T
#include <gecode/int.hh>
#include <gecode/minimodel.hh>
#include <gecode/search.hh>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "all-solutions.hpp"

namespace {

class Queens : public Gecode::Space {
 public:
  explicit Queens(int n) : rows_(*this, n, 0, n - 1) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        Gecode::rel(*this, rows_[i] != rows_[j]);
        Gecode::rel(*this, rows_[i] + i != rows_[j] + j);
        Gecode::rel(*this, rows_[i] - i != rows_[j] - j);
      }
    }
    Gecode::branch(*this, rows_, Gecode::INT_VAR_SIZE_MIN(), Gecode::INT_VAL_MIN());
  }
  Queens(Queens& other) : Gecode::Space(other) { rows_.update(*this, other.rows_); }
  Gecode::Space* copy() override { return new Queens(*this); }

 private:
  Gecode::IntVarArray rows_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s N   (N-Queens, all solutions, N >= 1)\n", argv[0]);
    return 2;
  }
  char* end = nullptr;
  const long n = std::strtol(argv[1], &end, 10);
  if (*end != '\0' || n < 1 || n > 64) {
    std::fprintf(stderr, "%s: N must be an integer in 1..64, got '%s'\n", argv[0], argv[1]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  return print_all_solutions(new Queens(static_cast<int>(n)), start);
}
