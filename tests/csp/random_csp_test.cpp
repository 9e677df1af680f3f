// The engine against brute-force enumeration on random small CSPs, in every configuration:
// every solution is found, each exactly once, and none is invalid.

#include <catch2/catch.hpp>

#include "random_problems.hpp"

TEST_CASE("random CSPs: the engine enumerates exactly the brute-force solutions", "[csp][random]") {
  std::mt19937 random(20240601);
  const std::vector<csp_test::Configuration> configurations = csp_test::all_configurations(true);
  std::uint64_t total_solutions = 0;
  for (int problem_index = 0; problem_index < 300; ++problem_index) {
    csp_test::RandomProblem problem = csp_test::make_random_problem(random);
    const std::vector<csp::Solution> expected = csp_test::brute_force_solutions(
        problem.model, [&](const csp::Solution& s) { return problem.satisfies_non_binary(s); });
    total_solutions += expected.size();
    for (const csp_test::Configuration& configuration : configurations) {
      INFO("problem " << problem_index << " (" << problem.model.variable_count() << " variables, "
                      << problem.model.binary_constraints().size() << " binary constraints) "
                      << configuration.describe());
      csp::Statistics statistics;
      const std::vector<csp::Solution> found =
          csp_test::sorted_solutions(problem.model, configuration.options(), &statistics);
      REQUIRE(found == expected);
      CHECK(statistics.solutions == expected.size());
      const std::uint64_t leaves = statistics.failures + statistics.solutions;
      CHECK(statistics.backtracks + 1 == leaves);
      if (configuration.branching == csp::Branching::binary)
        CHECK(statistics.nodes == 2 * leaves - 1);
      CHECK(problem.partial_contracts_kept());
    }
  }
  // The generator must produce both satisfiable and unsatisfiable problems to mean anything.
  CHECK(total_solutions > 100);
}

TEST_CASE("random CSPs: the first solution is a solution, or none exists", "[csp][random]") {
  std::mt19937 random(7);
  for (int problem_index = 0; problem_index < 200; ++problem_index) {
    csp_test::RandomProblem problem = csp_test::make_random_problem(random);
    const std::vector<csp::Solution> expected = csp_test::brute_force_solutions(
        problem.model, [&](const csp::Solution& s) { return problem.satisfies_non_binary(s); });
    for (const csp_test::Configuration& configuration : csp_test::all_configurations(false)) {
      INFO("problem " << problem_index << " " << configuration.describe());
      const csp::SolveResult result = csp::find_first(problem.model, configuration.options());
      if (expected.empty()) {
        CHECK(result.complete());
        CHECK(result.solutions.empty());
      } else {
        REQUIRE(result.solutions.size() == 1);
        CHECK(std::binary_search(expected.begin(), expected.end(), result.solutions[0]));
        CHECK(result.status == csp::SearchStatus::solution_limit);
      }
    }
  }
}
