// Limits (nodes, time, solutions), cancellation, the solution callback, stored solutions and the
// consistency of statistics.

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "example_models.hpp"
#include "test_support.hpp"

TEST_CASE("a node limit stops the search at exactly that many nodes", "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(10);
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(false)) {
    for (const std::uint64_t limit : {1, 2, 17, 1000}) {
      INFO(configuration.describe() << " limit " << limit);
      csp::SolveOptions options = configuration.options();
      options.limits.nodes = limit;
      const csp::SolveResult result = csp::count_solutions(model, options);
      CHECK(result.status == csp::SearchStatus::node_limit);
      CHECK(result.statistics.nodes == limit);
    }
  }
  csp::SolveOptions options;
  options.limits.nodes = 0;
  const csp::SolveResult nothing = csp::count_solutions(model, options);
  CHECK(nothing.status == csp::SearchStatus::node_limit);
  CHECK(nothing.statistics.nodes == 0);
}

TEST_CASE("a node limit larger than the tree does not change the result", "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(8);
  csp::SolveOptions options;
  options.limits.nodes = 767;  // exactly the tree (see nqueens_test.cpp)
  const csp::SolveResult result = csp::count_solutions(model, options);
  CHECK(result.complete());
  CHECK(result.statistics.solutions == 92);
}

TEST_CASE("a time limit stops a long search promptly", "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(16);  // all solutions: many seconds
  csp::SolveOptions options;
  options.limits.seconds = 0.05;
  const csp::SolveResult result = csp::count_solutions(model, options);
  CHECK(result.status == csp::SearchStatus::time_limit);
  CHECK(result.statistics.seconds >= 0.05);
  CHECK(result.statistics.seconds < 2.0);
  CHECK(result.statistics.nodes > 0);
}

TEST_CASE("the first solve's time limit covers building the solver", "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(8);
  csp::Solver solver(model);
  csp::SolveOptions none_left;
  none_left.limits.seconds = 0;
  const csp::SolveResult unbuilt = solver.solve(none_left);
  CHECK(unbuilt.status == csp::SearchStatus::time_limit);
  CHECK(unbuilt.statistics.nodes == 0);
  // Building was stopped, not done: the next solve builds and finds all 92 solutions.
  CHECK(solver.solve().statistics.solutions == 92);
}

TEST_CASE("cancellation stops the search, from another thread or before it starts",
          "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(16);
  std::atomic<bool> cancel{false};
  csp::SolveOptions options;
  options.cancel = &cancel;
  std::thread canceller([&cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cancel.store(true);
  });
  const csp::SolveResult result = csp::count_solutions(model, options);
  canceller.join();
  CHECK(result.status == csp::SearchStatus::cancelled);
  CHECK(result.statistics.seconds < 5.0);

  const csp::SolveResult at_once = csp::count_solutions(model, options);  // flag still set
  CHECK(at_once.status == csp::SearchStatus::cancelled);
  CHECK(at_once.statistics.nodes == 0);
}

TEST_CASE("solution limit, callback and stored solutions", "[csp][limits]") {
  csp::Model model = csp_examples::make_queens_model(8);

  csp::SolveOptions limited;
  limited.limits.solutions = 5;
  limited.stored_solutions = 100;
  const csp::SolveResult five = csp::Solver(model).solve(limited);
  CHECK(five.status == csp::SearchStatus::solution_limit);
  CHECK(five.statistics.solutions == 5);
  CHECK(five.solutions.size() == 5);

  csp::SolveOptions none;
  none.limits.solutions = 0;
  const csp::SolveResult zero = csp::count_solutions(model, none);
  CHECK(zero.status == csp::SearchStatus::solution_limit);
  CHECK(zero.statistics.nodes == 0);

  csp::SolveOptions counting;
  counting.stored_solutions = 3;
  std::vector<csp::Solution> seen;
  counting.on_solution = [&seen](const csp::DomainView& domains) {
    seen.push_back(csp_test::read_assignment(domains));
    return true;
  };
  const csp::SolveResult all = csp::Solver(model).solve(counting);
  CHECK(all.complete());
  CHECK(all.statistics.solutions == 92);
  CHECK(seen.size() == 92);
  REQUIRE(all.solutions.size() == 3);
  CHECK(std::equal(all.solutions.begin(), all.solutions.end(), seen.begin()));
  CHECK(std::equal(five.solutions.begin(), five.solutions.end(), seen.begin()));

  csp::SolveOptions stopping;
  int calls = 0;
  stopping.on_solution = [&calls](const csp::DomainView&) { return ++calls < 3; };
  const csp::SolveResult three = csp::count_solutions(model, stopping);
  CHECK(three.status == csp::SearchStatus::stopped_by_callback);
  CHECK(three.statistics.solutions == 3);
  CHECK(three.solutions.empty());
}

TEST_CASE("solving twice gives the same result and statistics add up", "[csp][statistics]") {
  csp::Model model = csp_examples::make_queens_model(9);
  csp::Solver solver(model);
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    INFO(configuration.describe());
    const csp::SolveResult first = solver.solve(configuration.options());
    const csp::SolveResult second = solver.solve(configuration.options());
    CHECK(first.statistics.solutions == 352);
    CHECK(second.statistics.nodes == first.statistics.nodes);
    CHECK(second.statistics.failures == first.statistics.failures);
    CHECK(second.statistics.revisions == first.statistics.revisions);
    CHECK(second.statistics.constraint_checks == first.statistics.constraint_checks);
    CHECK(first.statistics.max_depth >= 1);
    // d-way: one decision per variable; binary: a refuted value stays on the stack too.
    CHECK(first.statistics.max_depth <=
          (configuration.branching == csp::Branching::d_way ? 9U : 9U * 8U));
    CHECK(first.statistics.revisions > 0);
    CHECK(first.statistics.constraint_checks >= first.statistics.revisions);

    csp::Statistics sum = first.statistics;
    sum += second.statistics;
    CHECK(sum.nodes == 2 * first.statistics.nodes);
    CHECK(sum.solutions == 704);
    CHECK(sum.max_depth == first.statistics.max_depth);
  }
}

TEST_CASE("MAC prunes at least as much as forward checking", "[csp][statistics]") {
  for (int n = 6; n <= 10; ++n) {
    csp::Model model = csp_examples::make_queens_model(n);
    for (const csp::Branching branching : {csp::Branching::binary, csp::Branching::d_way}) {
      csp::SolveOptions fc;
      fc.branching = branching;
      fc.variable_order = csp::VariableOrder::input;
      csp::SolveOptions mac = fc;
      mac.propagation = csp::Propagation::arc_consistency;
      // With a static order the MAC tree is a subtree of the forward-checking tree.
      CHECK(csp::count_solutions(model, mac).statistics.nodes <=
            csp::count_solutions(model, fc).statistics.nodes);
    }
  }
}
