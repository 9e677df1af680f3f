// Deep search: a chain of 10^6 variables solved one decision per variable. The search is a loop
// with an explicit stack, so it needs no call stack proportional to the depth.

#include <catch2/catch.hpp>

#include <algorithm>

#include "test_support.hpp"

namespace {

constexpr std::uint32_t chain_length = 1'000'000;

// x[i] in {0, 1, 2}, x[i] != x[i+1], x[0] = 0 forced by a unary constraint: every variable after
// the first keeps two values after forward checking, so each one is a decision.
csp::Model make_chain() {
  csp::Model model;
  const std::vector<csp::Variable> x = model.add_variables("x", chain_length, 0, 2);
  model.add_binary(x[0], x[0], [](csp::Value a, csp::Value) { return a == 0; });
  for (std::uint32_t i = 0; i + 1 < chain_length; ++i)
    model.add_binary(x[i], x[i + 1], [](csp::Value a, csp::Value b) { return a != b; });
  return model;
}

void check_chain_solution(const csp::SolveResult& result) {
  REQUIRE(result.solutions.size() == 1);
  const csp::Solution& s = result.solutions[0];
  CHECK(s[0] == 0);
  std::uint32_t violations = 0;
  for (std::uint32_t i = 0; i + 1 < chain_length; ++i) violations += s[i] == s[i + 1] ? 1 : 0;
  CHECK(violations == 0);
}

}  // namespace

TEST_CASE("a chain of 10^6 variables is searched 10^6 decisions deep", "[csp][deep]") {
  csp::Model model = make_chain();
  csp::Solver solver(model);

  csp::SolveOptions input_order;
  input_order.variable_order = csp::VariableOrder::input;
  input_order.limits.solutions = 1;
  input_order.stored_solutions = 1;
  const csp::SolveResult by_input = solver.solve(input_order);
  check_chain_solution(by_input);
  CHECK(by_input.statistics.max_depth == chain_length - 1);
  CHECK(by_input.statistics.failures == 0);

  csp::SolveOptions mrv_mac = input_order;
  mrv_mac.variable_order = csp::VariableOrder::smallest_domain;
  mrv_mac.propagation = csp::Propagation::arc_consistency;
  mrv_mac.branching = csp::Branching::d_way;
  const csp::SolveResult by_size = solver.solve(mrv_mac);
  check_chain_solution(by_size);
  CHECK(by_size.statistics.max_depth == chain_length - 1);
}

TEST_CASE("a propagation cascade through 10^6 variables is undone on backtrack", "[csp][deep]") {
  // x[i] in {0, 1}, x[i] == x[i+1], and a global constraint wants the last variable to be 1:
  // x[0] = 0 fixes the whole chain to 0 (10^6 trailed changes in one node) and fails; x[0] != 0
  // must see every domain restored, fixes the chain to 1 and succeeds.
  csp::Model model;
  const std::vector<csp::Variable> x = model.add_variables("x", chain_length, 0, 1);
  for (std::uint32_t i = 0; i + 1 < chain_length; ++i)
    model.add_binary(
        x[i], x[i + 1], [](csp::Value a, csp::Value b) { return a == b; });
  model.add_global("last is 1",
                   [&x](const csp::DomainView& domains) { return domains.value(x.back()) == 1; });
  csp::SolveOptions options;
  options.variable_order = csp::VariableOrder::input;
  const csp::SolveResult result = csp::find_all(model, options);
  REQUIRE(result.statistics.solutions == 1);
  CHECK(std::all_of(result.solutions[0].begin(), result.solutions[0].end(),
                    [](csp::Value v) { return v == 1; }));
  CHECK(result.statistics.failures == 1);
  CHECK(result.statistics.nodes == 3);
}
