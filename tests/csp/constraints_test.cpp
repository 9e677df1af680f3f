// Partial constraints (with undo on backtrack), global constraints, custom propagators, table
// and unary constraints, and declaration errors.

#include <catch2/catch.hpp>

#include <optional>
#include <stdexcept>

#include "example_models.hpp"
#include "random_problems.hpp"

namespace {

// N-Queens as ONE partial constraint with incremental state: which columns and diagonals are
// taken. It rejects a queen attacking an earlier one, and undoes its bookkeeping on backtrack.
class QueensNoAttack final : public csp::PartialConstraint {
 public:
  explicit QueensNoAttack(const std::vector<csp::Variable>& rows,
                          std::shared_ptr<csp_test::PartialCallLog> log)
      : PartialConstraint("no-attack", rows),
        n_(static_cast<int>(rows.size())),
        column_(n_, 0),
        diagonal_(2 * n_, 0),
        anti_diagonal_(2 * n_, 0),
        log_(std::move(log)) {}

  bool on_assign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    const int row = static_cast<int>(x.index);
    const bool free =
        column_[v] == 0 && diagonal_[row + v] == 0 && anti_diagonal_[row - v + n_] == 0;
    if (free) mark(row, v, +1);
    log_->on_assign(domains, x, v, free);
    return free;
  }
  void on_unassign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    mark(static_cast<int>(x.index), v, -1);
    log_->on_unassign(domains, x, v);
  }
  bool is_clear() const {
    const auto zero = [](const std::vector<int>& counts) {
      return std::all_of(counts.begin(), counts.end(), [](int c) { return c == 0; });
    };
    return zero(column_) && zero(diagonal_) && zero(anti_diagonal_);
  }

 private:
  void mark(int row, int column, int delta) {
    column_[column] += delta;
    diagonal_[row + column] += delta;
    anti_diagonal_[row - column + n_] += delta;
  }
  int n_;
  std::vector<int> column_, diagonal_, anti_diagonal_;
  std::shared_ptr<csp_test::PartialCallLog> log_;
};

// The diagonal constraints of N-Queens as one propagator: when a queen is fixed, remove the
// squares it attacks diagonally from every other row.
class DiagonalPropagator final : public csp::Propagator {
 public:
  DiagonalPropagator(const std::vector<csp::Variable>& rows, csp::PropagatorWake wake)
      : Propagator("diagonals", rows, wake) {}

  // Not idempotent (a queen it fixes is not seen in the same run), so not_fixpoint.
  csp::PropagationStatus propagate(csp::Pruner& pruner) override {
    const auto rows = scope();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!pruner.domains().is_fixed(rows[i])) continue;
      const csp::Value column = pruner.domains().value(rows[i]);
      for (std::size_t j = 0; j < rows.size(); ++j) {
        const auto distance = static_cast<csp::Value>(j > i ? j - i : i - j);
        if (j != i && !(pruner.remove(rows[j], column + distance) &&
                        pruner.remove(rows[j], column - distance)))
          return csp::PropagationStatus::failed;
      }
    }
    return csp::PropagationStatus::not_fixpoint;
  }
};

}  // namespace

TEST_CASE("a partial constraint alone solves N-Queens and is undone on backtrack",
          "[csp][partial]") {
  for (int n = 1; n <= 8; ++n) {
    csp::Model model;
    const auto rows = model.add_variables("q", static_cast<std::size_t>(n), 0, n - 1);
    auto log = std::make_shared<csp_test::PartialCallLog>();
    auto& constraint = static_cast<QueensNoAttack&>(
        model.add_partial(std::make_unique<QueensNoAttack>(rows, log)));
    for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
      INFO("N=" << n << " " << configuration.describe());
      const csp::SolveResult result = csp::count_solutions(model, configuration.options());
      CHECK(result.statistics.solutions == csp_test::queens_solutions[n]);
      CHECK(constraint.is_clear());
      CHECK_FALSE(log->contract_broken);
      CHECK(log->accepted.empty());
    }
    // Some calls were rejected (never undone), the others undone one by one.
    CHECK(log->undo_calls <= log->assign_calls);
    if (n >= 4) CHECK(log->undo_calls < log->assign_calls);
  }
}

TEST_CASE("a partial constraint is told about variables fixed by propagation and at the root",
          "[csp][partial]") {
  // a = 1 at the root; b != a by forward checking leaves b = 0, which the partial sees.
  csp::Model model;
  const csp::Variable a = model.add_variable("a", 1, 1);
  const csp::Variable b = model.add_variable("b", 0, 1);
  model.add_binary(a, b, [](csp::Value x, csp::Value y) { return x != y; });
  auto log = std::make_shared<csp_test::PartialCallLog>();
  struct Recorder final : csp::PartialConstraint {
    std::vector<std::pair<std::uint32_t, csp::Value>> seen;
    std::shared_ptr<csp_test::PartialCallLog> log;
    Recorder(std::vector<csp::Variable> scope, std::shared_ptr<csp_test::PartialCallLog> l)
        : PartialConstraint("recorder", std::move(scope)), log(std::move(l)) {}
    bool on_assign(const csp::DomainView& d, csp::Variable x, csp::Value v) override {
      seen.emplace_back(x.index, v);
      log->on_assign(d, x, v, true);
      return true;
    }
    void on_unassign(const csp::DomainView& d, csp::Variable x, csp::Value v) override {
      log->on_unassign(d, x, v);
    }
  };
  auto& recorder =
      static_cast<Recorder&>(model.add_partial(std::make_unique<Recorder>(std::vector{a, b}, log)));
  const csp::SolveResult result = csp::find_all(model);
  REQUIRE(result.solutions == std::vector<csp::Solution>{{1, 0}});
  CHECK(result.statistics.nodes == 1);
  CHECK(recorder.seen == std::vector<std::pair<std::uint32_t, csp::Value>>{{0, 1}, {1, 0}});
  CHECK(log->undo_calls == 2);
  CHECK_FALSE(log->contract_broken);
}

TEST_CASE("global constraints are checked on complete assignments only", "[csp][global]") {
  csp::Model model = csp_examples::make_queens_model(6);
  int calls = 0;
  bool saw_partial_assignment = false;
  model.add_global("first queen left of last", [&](const csp::DomainView& domains) {
    ++calls;
    for (std::uint32_t var = 0; var < domains.variable_count(); ++var)
      saw_partial_assignment |= !domains.is_fixed(csp::Variable{var});
    return domains.value(csp::Variable{0}) < domains.value(csp::Variable{5});
  });
  const csp::SolveResult result = csp::count_solutions(model);
  CHECK(result.statistics.solutions == 2);  // half of the 4 (mirror symmetry)
  CHECK(calls == 4);
  CHECK_FALSE(saw_partial_assignment);
  // A rejected complete assignment is a failed leaf.
  csp::Model plain = csp_examples::make_queens_model(6);
  CHECK(result.statistics.failures == csp::count_solutions(plain).statistics.failures + 2);
}

TEST_CASE("a custom propagator prunes through the engine and is undone", "[csp][propagator]") {
  for (const csp::PropagatorWake wake :
       {csp::PropagatorWake::on_fix, csp::PropagatorWake::on_domain_change}) {
    for (int n = 1; n <= 8; ++n) {
      csp::Model model;
      const auto rows = model.add_variables("q", static_cast<std::size_t>(n), 0, n - 1);
      for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = i + 1; j < rows.size(); ++j)
          model.add_binary(rows[i], rows[j], [](csp::Value a, csp::Value b) { return a != b; });
      model.add_propagator(std::make_unique<DiagonalPropagator>(rows, wake));
      csp::Solver solver(model);
      for (const csp_test::Configuration& configuration : csp_test::all_configurations(false)) {
        INFO("N=" << n << " " << configuration.describe());
        const csp::SolveResult result = solver.solve(configuration.options());
        CHECK(result.statistics.solutions == csp_test::queens_solutions[n]);
        CHECK(result.statistics.propagator_runs > 0);
      }
    }
  }
}

TEST_CASE("table constraints, unary constraints and sparse domains", "[csp][binary]") {
  csp::Model model;
  const csp::Variable x = model.add_variable("x", std::vector<csp::Value>{5, 100, 250});
  const csp::Variable y = model.add_variable("y", 0, 3);
  const csp::Variable z = model.add_variable("z", -2, 2);
  model.add_allowed_pairs(x, y, {{5, 0}, {100, 1}, {250, 2}, {250, 3}, {7, 1}});
  model.add_forbidden_pairs(y, z, {{0, 0}, {1, -1}, {2, 2}, {3, 2}});
  model.add_binary(z, z, [](csp::Value a, csp::Value) { return a != 1; });  // unary
  const std::vector<csp::Solution> expected = csp_test::brute_force_solutions(model, {});
  REQUIRE(expected.size() == 12);  // 4 (x, y) pairs, each with 3 of the z in {-2,-1,0,2}
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    INFO(configuration.describe());
    CHECK(csp_test::sorted_solutions(model, configuration.options()) == expected);
  }
}

TEST_CASE("domains of more than 64 values use several words", "[csp][binary]") {
  // x in 0..199, y in 0..199: y = x + 130 has 70 solutions, all beyond the first word of y.
  csp::Model model;
  const csp::Variable x = model.add_variable("x", 0, 199);
  const csp::Variable y = model.add_variable("y", 0, 199);
  model.add_binary(x, y, [](csp::Value a, csp::Value b) { return b == a + 130; });
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    INFO(configuration.describe());
    const std::vector<csp::Solution> found =
        csp_test::sorted_solutions(model, configuration.options());
    REQUIRE(found.size() == 70);
    CHECK(found.front() == csp::Solution{0, 130});
    CHECK(found.back() == csp::Solution{69, 199});
  }
}

TEST_CASE("pairs too large for support tables fall back to the predicates", "[csp][binary]") {
  // 400 x 400 values exceed the table size: the predicate is evaluated during search.
  csp::Model model;
  const csp::Variable x = model.add_variable("x", 0, 399);
  const csp::Variable y = model.add_variable("y", 0, 399);
  const csp::Variable z = model.add_variable("z", 0, 399);
  model.add_binary(
      x, y, [](csp::Value a, csp::Value b) { return a + b == 399; });
  model.add_binary(y, z, [](csp::Value a, csp::Value b) { return a == b && a % 100 == 0; });
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(false)) {
    INFO(configuration.describe());
    const std::vector<csp::Solution> found =
        csp_test::sorted_solutions(model, configuration.options());
    CHECK(found == std::vector<csp::Solution>{
                       {99, 300, 300}, {199, 200, 200}, {299, 100, 100}, {399, 0, 0}});
  }
}

TEST_CASE("an empty or contradictory model", "[csp][binary]") {
  csp::Model empty;
  const csp::SolveResult nothing = csp::find_all(empty);
  CHECK(nothing.complete());
  CHECK(nothing.statistics.solutions == 1);  // the empty assignment
  CHECK(nothing.statistics.nodes == 1);

  csp::Model contradictory;
  const csp::Variable x = contradictory.add_variable("x", 0, 3);
  contradictory.add_binary(x, x, [](csp::Value, csp::Value) { return false; });
  const csp::SolveResult none = csp::find_all(contradictory);
  CHECK(none.complete());
  CHECK(none.statistics.solutions == 0);
  CHECK(none.statistics.failures == 1);
}

TEST_CASE("declaration errors are reported with the name of what is wrong", "[csp][errors]") {
  csp::Model model;
  CHECK_THROWS_WITH(model.add_variable("x", 3, 2),
                    Catch::Contains("'x'") && Catch::Contains("empty"));
  CHECK_THROWS_AS(model.add_variable("e", std::vector<csp::Value>{}), std::invalid_argument);
  CHECK_THROWS_WITH(model.add_variable("wide", 0, 1 << 25), Catch::Contains("'wide'"));
  const csp::Variable a = model.add_variable("a", 0, 1);
  CHECK_THROWS_WITH(model.add_binary(
                        a, csp::Variable{7}, [](csp::Value, csp::Value) { return true; }, "c1"),
                    Catch::Contains("variable index 7") && Catch::Contains("'c1'"));
  CHECK_THROWS_AS(model.add_binary(a, a, csp::BinaryPredicate{}), std::invalid_argument);
  CHECK_THROWS_AS(model.add_global("g", csp::GlobalCheck{}), std::invalid_argument);
  CHECK_THROWS_AS(model.add_partial(nullptr), std::invalid_argument);

  csp::SolveOptions custom;
  custom.variable_order = csp::VariableOrder::custom;
  CHECK_THROWS_WITH(csp::find_first(model, custom), Catch::Contains("custom_variable_ordering"));
  csp::SolveOptions custom_values;
  custom_values.value_order = csp::ValueOrder::custom;
  CHECK_THROWS_WITH(csp::find_first(model, custom_values),
                    Catch::Contains("custom_value_ordering"));
}

namespace {

// Removes 0 from its first variable at its first run (waking itself: it watches every change)
// and records what next_fixed() hands out; reports the status it was built with.
class SelfWakingPropagator final : public csp::Propagator {
 public:
  SelfWakingPropagator(std::vector<csp::Variable> scope, csp::PropagationStatus status)
      : Propagator("self-waking", std::move(scope), csp::PropagatorWake::on_domain_change),
        status_(status) {}

  csp::PropagationStatus propagate(csp::Pruner& pruner) override {
    ++runs;
    if (!pruner.remove(scope()[0], 0)) return csp::PropagationStatus::failed;
    while (const std::optional<csp::Variable> x = pruner.next_fixed()) fixed.push_back(x->index);
    return status_;
  }

  int runs = 0;
  std::vector<std::uint32_t> fixed;

 private:
  csp::PropagationStatus status_;
};

}  // namespace

TEST_CASE("a propagator at its fixpoint is not woken by its own removals", "[csp][propagator]") {
  for (const csp::PropagationStatus status :
       {csp::PropagationStatus::fixpoint, csp::PropagationStatus::not_fixpoint}) {
    csp::Model model;
    const csp::Variable x = model.add_variable("x", 0, 2);
    const csp::Variable y = model.add_variable("y", 0, 2);
    auto& propagator = static_cast<SelfWakingPropagator&>(
        model.add_propagator(std::make_unique<SelfWakingPropagator>(std::vector{x, y}, status)));
    csp::SolveOptions root_only;
    root_only.limits.nodes = 1;
    const csp::SolveResult result = csp::Solver(model).solve(root_only);
    CHECK(result.status == csp::SearchStatus::node_limit);
    // not_fixpoint: woken again by its removal of x = 0, a second run that removes nothing.
    CHECK(propagator.runs == (status == csp::PropagationStatus::fixpoint ? 1 : 2));
    CHECK(result.statistics.propagator_runs == static_cast<std::uint64_t>(propagator.runs));
  }
}

TEST_CASE("next_fixed hands out the variables fixed before and during the run, in order",
          "[csp][propagator]") {
  // b = 1 at the root; the propagator's removal of a = 0 fixes a = 1 during its own run.
  csp::Model model;
  const csp::Variable a = model.add_variable("a", 0, 1);
  const csp::Variable b = model.add_variable("b", 1, 1);
  auto& propagator = static_cast<SelfWakingPropagator&>(model.add_propagator(
      std::make_unique<SelfWakingPropagator>(std::vector{a, b}, csp::PropagationStatus::fixpoint)));
  const csp::SolveResult result = csp::find_all(model);
  CHECK(result.solutions == std::vector<csp::Solution>{{1, 1}});
  CHECK(propagator.runs == 1);
  CHECK(propagator.fixed == std::vector<std::uint32_t>{1, 0});
}
