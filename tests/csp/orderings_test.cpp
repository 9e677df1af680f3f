// Variable orderings (input, smallest domain, dom/deg, user supplied) with their tie-breaks,
// and value orderings (ascending, descending, least constraining, user supplied).

#include <catch2/catch.hpp>

#include <stdexcept>

#include "random_problems.hpp"

namespace {

// A value ordering that keeps ascending order and records which variable each node branched on.
struct SelectionRecorder final : csp::ValueOrdering {
  std::vector<std::uint32_t> selected;
  void order(const csp::DomainView&, csp::Variable x, std::span<csp::Value>) override {
    selected.push_back(x.index);
  }
};

// The first variable chosen by `order` on `model` (one node, d-way, so the ordering is asked once).
std::uint32_t first_choice(csp::Model& model, csp::VariableOrder order) {
  SelectionRecorder recorder;
  csp::SolveOptions options;
  options.variable_order = order;
  options.branching = csp::Branching::d_way;
  options.value_order = csp::ValueOrder::custom;
  options.custom_value_ordering = &recorder;
  options.limits.nodes = 2;  // the root and its first child: one selection
  csp::Solver(model).solve(options);
  REQUIRE(recorder.selected.size() == 1);
  return recorder.selected[0];
}

// User-supplied incremental ordering: the unfixed variable of HIGHEST index, kept with a cursor
// like the built-in input order. It also mirrors every domain size from the events alone and
// checks them against the domains, so it tests the engine's event contract.
class HighestIndexFirst final : public csp::VariableOrdering {
 public:
  void start(const csp::DomainView& domains) override {
    sizes_.clear();
    for (std::uint32_t var = 0; var < domains.variable_count(); ++var)
      sizes_.push_back(domains.size(csp::Variable{var}));
    cursor_ = static_cast<std::int64_t>(sizes_.size()) - 1;
  }
  void domain_size_changed(const csp::DomainView& domains, csp::Variable x, std::uint32_t old_size,
                           std::uint32_t new_size) override {
    ++events;
    if (sizes_[x.index] != old_size || domains.size(x) != new_size || old_size == new_size ||
        new_size == 0 || old_size == 0)
      contract_broken = true;
    sizes_[x.index] = new_size;
    if (old_size < 2 && new_size >= 2 && x.index > cursor_) cursor_ = x.index;
  }
  csp::Variable select(const csp::DomainView& domains) override {
    for (std::uint32_t var = 0; var < sizes_.size(); ++var)
      if (sizes_[var] != domains.size(csp::Variable{var}))
        contract_broken = true;  // our mirror disagrees (wipe-outs are never seen here)
    while (sizes_[static_cast<std::size_t>(cursor_)] < 2) --cursor_;
    return csp::Variable{static_cast<std::uint32_t>(cursor_)};
  }

  bool contract_broken = false;
  std::uint64_t events = 0;

 private:
  std::vector<std::uint32_t> sizes_;
  std::int64_t cursor_ = 0;
};

// Tries the values in descending order (a user-supplied value ordering).
struct Descending final : csp::ValueOrdering {
  void order(const csp::DomainView&, csp::Variable, std::span<csp::Value> values) override {
    std::reverse(values.begin(), values.end());
  }
};

}  // namespace

TEST_CASE("input order picks the lowest unfixed index", "[csp][ordering]") {
  csp::Model model;
  model.add_variable("fixed", 4, 4);
  model.add_variable("a", 0, 5);
  model.add_variable("b", 0, 1);
  CHECK(first_choice(model, csp::VariableOrder::input) == 1);
}

TEST_CASE("smallest domain first breaks ties by the lowest index", "[csp][ordering]") {
  csp::Model model;
  model.add_variable("a", 0, 2);
  model.add_variable("b", std::vector<csp::Value>{3, 9});
  model.add_variable("c", 0, 1);
  model.add_variable("d", 0, 3);
  CHECK(first_choice(model, csp::VariableOrder::smallest_domain) == 1);
}

TEST_CASE("dom/deg minimises size/degree exactly, lowest index on ties, degree 0 last",
          "[csp][ordering]") {
  csp::Model model;
  const csp::Variable lonely = model.add_variable("lonely", 0, 1);  // degree 0: last
  const csp::Variable a = model.add_variable("a", 0, 3);            // 4 / 2 = 2
  const csp::Variable b = model.add_variable("b", 0, 2);            // 3 / 3 = 1
  const csp::Variable c = model.add_variable("c", 0, 5);            // 6 / 6 = 1
  const auto any = [](csp::Value, csp::Value) { return true; };
  model.add_binary(a, b, any);
  model.add_binary(a, c, any);
  model.add_binary(b, c, any);
  model.add_binary(b, c, any);
  for (int i = 0; i < 4; ++i)
    model.add_binary(c, c, any);  // unary, counted twice each in the degree of c
  REQUIRE(model.degree(lonely) == 0);
  REQUIRE(model.degree(b) == 3);
  REQUIRE(model.degree(c) == 11);  // 3 binary + 4 unary x 2: 6/11 < 1
  CHECK(first_choice(model, csp::VariableOrder::domain_over_degree) == c.index);

  csp::Model tie;
  const csp::Variable x = tie.add_variable("x", 0, 3);  // 4 / 2
  const csp::Variable y = tie.add_variable("y", 0, 1);  // 2 / 1
  const csp::Variable z = tie.add_variable("z", 0, 1);
  tie.add_binary(x, y, any);
  tie.add_binary(x, z, any);
  CHECK(first_choice(tie, csp::VariableOrder::domain_over_degree) == x.index);

  csp::Model only_lonely;
  only_lonely.add_variable("l1", 0, 1);
  only_lonely.add_variable("l2", 0, 1);
  CHECK(first_choice(only_lonely, csp::VariableOrder::domain_over_degree) == 0);
}

TEST_CASE("smallest domain first re-selects after propagation", "[csp][ordering]") {
  // After a = 0, forward checking shrinks c to 2 values: c is chosen next, not b.
  csp::Model model;
  const csp::Variable a = model.add_variable("a", 0, 1);
  const csp::Variable b = model.add_variable("b", 0, 2);
  const csp::Variable c = model.add_variable("c", 0, 3);
  model.add_binary(
      a, c, [](csp::Value x, csp::Value y) { return x != 0 || y >= 2; });
  model.add_binary(b, c, [](csp::Value, csp::Value) { return true; });
  SelectionRecorder recorder;
  csp::SolveOptions options;
  options.value_order = csp::ValueOrder::custom;
  options.custom_value_ordering = &recorder;
  options.branching = csp::Branching::d_way;
  csp::find_first(model, options);
  CHECK(recorder.selected == std::vector<std::uint32_t>{a.index, c.index, b.index});
}

TEST_CASE("a user-supplied incremental ordering drives the search and sees mirrored events",
          "[csp][ordering]") {
  std::mt19937 random(99);
  for (int problem_index = 0; problem_index < 150; ++problem_index) {
    csp_test::RandomProblem problem = csp_test::make_random_problem(random);
    const std::vector<csp::Solution> expected = csp_test::brute_force_solutions(
        problem.model, [&](const csp::Solution& s) { return problem.satisfies_non_binary(s); });
    for (const csp::Propagation propagation :
         {csp::Propagation::forward_checking, csp::Propagation::arc_consistency}) {
      for (const csp::Branching branching : {csp::Branching::binary, csp::Branching::d_way}) {
        INFO("problem " << problem_index << " " << csp::to_string(propagation) << " "
                        << csp::to_string(branching));
        HighestIndexFirst ordering;
        Descending descending;
        csp::SolveOptions options;
        options.propagation = propagation;
        options.branching = branching;
        options.variable_order = csp::VariableOrder::custom;
        options.custom_variable_ordering = &ordering;
        options.value_order = csp::ValueOrder::custom;
        options.custom_value_ordering = &descending;
        CHECK(csp_test::sorted_solutions(problem.model, options) == expected);
        CHECK_FALSE(ordering.contract_broken);
        CHECK(problem.partial_contracts_kept());
      }
    }
  }
}

TEST_CASE("a user ordering that returns a fixed variable is an error", "[csp][ordering]") {
  struct AlwaysZero final : csp::VariableOrdering {
    void start(const csp::DomainView&) override {}
    void domain_size_changed(const csp::DomainView&, csp::Variable, std::uint32_t,
                             std::uint32_t) override {}
    csp::Variable select(const csp::DomainView&) override { return csp::Variable{0}; }
  };
  csp::Model model;
  model.add_variable("fixed", 1, 1);
  model.add_variable("free", 0, 1);
  AlwaysZero bad;
  csp::SolveOptions options;
  options.variable_order = csp::VariableOrder::custom;
  options.custom_variable_ordering = &bad;
  CHECK_THROWS_AS(csp::find_first(model, options), std::logic_error);
}

TEST_CASE("value orders: ascending, descending and least constraining", "[csp][ordering]") {
  // x = 0 removes 2 values of y, x = 1 none, x = 2 one: least constraining tries 1, 2, 0.
  csp::Model model;
  const csp::Variable x = model.add_variable("x", 0, 2);
  const csp::Variable y = model.add_variable("y", 0, 3);
  model.add_forbidden_pairs(x, y, {{0, 0}, {0, 1}, {2, 3}});
  csp::SolveOptions options;
  options.variable_order = csp::VariableOrder::input;
  options.branching = csp::Branching::d_way;
  const auto first_solutions = [&](csp::ValueOrder order) {
    options.value_order = order;
    options.stored_solutions = 12;
    std::vector<csp::Value> x_values;
    for (const csp::Solution& s : csp::Solver(model).solve(options).solutions)
      if (x_values.empty() || x_values.back() != s[0]) x_values.push_back(s[0]);
    return x_values;
  };
  CHECK(first_solutions(csp::ValueOrder::ascending) == std::vector<csp::Value>{0, 1, 2});
  CHECK(first_solutions(csp::ValueOrder::descending) == std::vector<csp::Value>{2, 1, 0});
  CHECK(first_solutions(csp::ValueOrder::least_constraining) == std::vector<csp::Value>{1, 2, 0});
}
