// N-Queens on the engine: solution counts for every configuration, and Gecode's exact node and
// failure counts for the Gecode-like configuration (binary branching, forward checking, smallest
// domain first with lowest-index ties, ascending values).

#include <catch2/catch.hpp>

#include "example_models.hpp"
#include "test_support.hpp"

TEST_CASE("N-Queens counts for N=4..10 in every propagation, ordering and branching",
          "[csp][nqueens]") {
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    for (int n = 4; n <= 10; ++n) {
      INFO(configuration.describe() << " N=" << n);
      csp::Model model = csp_examples::make_queens_model(n);
      const csp::SolveResult result = csp::count_solutions(model, configuration.options());
      CHECK(result.complete());
      CHECK(result.statistics.solutions == csp_test::queens_solutions[n]);
      // Exhaustive search: every leaf is a failure or a solution, every other node a choice
      // point whose alternatives after the first are backtracks.
      const std::uint64_t leaves = result.statistics.failures + result.statistics.solutions;
      CHECK(result.statistics.backtracks + 1 == leaves);
      if (configuration.branching == csp::Branching::binary)
        CHECK(result.statistics.nodes == 2 * leaves - 1);
    }
  }
}

TEST_CASE("N-Queens with the Gecode-like configuration reproduces Gecode 6.2's counts",
          "[csp][nqueens][gecode]") {
  // Measured with bench/gecode/nqueens-gecode.cpp (Gecode 6.2.0, DFS, INT_VAR_SIZE_MIN,
  // INT_VAL_MIN): {N, nodes, failures}.
  struct GecodeCounts {
    int n;
    std::uint64_t nodes;
    std::uint64_t failures;
  };
  const GecodeCounts gecode[] = {{1, 1, 0},         {2, 3, 2},           {3, 5, 3},
                                 {4, 11, 4},        {5, 27, 4},          {6, 79, 36},
                                 {7, 215, 68},      {8, 767, 292},       {9, 2955, 1126},
                                 {10, 11431, 4992}, {12, 232163, 101882}};
  csp::SolveOptions options;  // the defaults are the Gecode-like configuration
  REQUIRE(options.propagation == csp::Propagation::forward_checking);
  REQUIRE(options.branching == csp::Branching::binary);
  REQUIRE(options.variable_order == csp::VariableOrder::smallest_domain);
  REQUIRE(options.value_order == csp::ValueOrder::ascending);
  REQUIRE_FALSE(options.root_arc_consistency);
  for (const GecodeCounts& expected : gecode) {
    INFO("N=" << expected.n);
    csp::Model model = csp_examples::make_queens_model(expected.n);
    const csp::SolveResult result = csp::count_solutions(model, options);
    CHECK(result.statistics.nodes == expected.nodes);
    CHECK(result.statistics.failures == expected.failures);
  }
}

TEST_CASE("N-Queens first solutions are valid placements", "[csp][nqueens]") {
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(false)) {
    INFO(configuration.describe());
    const int n = 20;
    csp::Model model = csp_examples::make_queens_model(n);
    const csp::SolveResult result = csp::find_first(model, configuration.options());
    REQUIRE(result.solutions.size() == 1);
    CHECK(result.status == csp::SearchStatus::solution_limit);
    const csp::Solution& q = result.solutions[0];
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        CHECK(q[i] != q[j]);
        CHECK(std::abs(q[i] - q[j]) != j - i);
      }
    }
  }
}
