// The model of docs/csp-tutorial.md: a small exam timetable. Each step of the tutorial is a
// numbered section below; the tests at the end check the model against brute force.

#include <catch2/catch.hpp>

#include <array>
#include <optional>
#include <string>

#include "csp/csp.hpp"
#include "test_support.hpp"

namespace tutorial {

constexpr int slot_count = 4;      // time slots 0..3
constexpr int rooms_per_slot = 2;  // at most two exams at the same time

// Step 1: the data. Exams, and the pairs of exams that share students.
const std::array<std::string, 6> exams = {"algebra",   "biology",   "chemistry",
                                          "databases", "economics", "french"};
const std::array<std::pair<int, int>, 7> shared_students = {
    {{0, 1}, {0, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 5}, {4, 5}}};

// Step 4: a partial constraint with incremental state. It counts the exams fixed in each slot,
// rejects a third one, and undoes its count when the search backtracks.
class RoomCapacity final : public csp::PartialConstraint {
 public:
  explicit RoomCapacity(std::vector<csp::Variable> exam_slots)
      : PartialConstraint("room capacity", std::move(exam_slots)) {}

  bool on_assign(const csp::DomainView&, csp::Variable, csp::Value slot) override {
    if (exams_in_slot_[slot] == rooms_per_slot)
      return false;  // rejected: the engine will not call on_unassign for this one
    ++exams_in_slot_[slot];
    return true;
  }
  void on_unassign(const csp::DomainView&, csp::Variable, csp::Value slot) override {
    --exams_in_slot_[slot];
  }

 private:
  std::array<int, slot_count> exams_in_slot_{};
};

// Step 6 (optional): the same rule as a propagator, which prunes instead of only rejecting:
// once a slot is full, it is removed from the exams not yet placed. It is incremental: it counts
// only the exams placed since its last run (Pruner::next_fixed), saves each count on the trail
// (Pruner::save_for_undo) and takes it back in undo(). Exams its own removals place are handed
// out in the same run, so it ends at its fixpoint and says so.
class RoomCapacityPropagator final : public csp::Propagator {
 public:
  explicit RoomCapacityPropagator(std::vector<csp::Variable> exam_slots)
      : Propagator("room capacity (pruning)", std::move(exam_slots), csp::PropagatorWake::on_fix) {}

  csp::PropagationStatus propagate(csp::Pruner& pruner) override {
    while (const std::optional<csp::Variable> exam = pruner.next_fixed()) {
      const csp::Value slot = pruner.domains().value(*exam);
      if (exams_in_slot_[slot] == rooms_per_slot)
        return csp::PropagationStatus::failed;  // a third exam: nothing changed yet
      ++exams_in_slot_[slot];
      pruner.save_for_undo(static_cast<std::uint64_t>(slot));
      if (exams_in_slot_[slot] == rooms_per_slot) {
        for (const csp::Variable other : scope())
          if (!pruner.domains().is_fixed(other) && !pruner.remove(other, slot))
            return csp::PropagationStatus::failed;
      }
    }
    return csp::PropagationStatus::fixpoint;
  }
  void undo(const csp::DomainView&, std::uint64_t slot) override { --exams_in_slot_[slot]; }

 private:
  std::array<int, slot_count> exams_in_slot_{};
};

// Steps 2 to 5: the model.
csp::Model make_timetable(bool with_propagator) {
  csp::Model model;
  // Step 2: one variable per exam, its value the time slot.
  std::vector<csp::Variable> slot_of;
  for (const std::string& exam : exams)
    slot_of.push_back(model.add_variable(exam, 0, slot_count - 1));
  // Step 3: binary constraints. A predicate: exams sharing students are in different slots.
  for (const auto& [a, b] : shared_students) {
    model.add_binary(
        slot_of[a], slot_of[b], [](csp::Value x, csp::Value y) { return x != y; },
        exams[a] + " != " + exams[b]);
  }
  // ... and a table: algebra is strictly before databases (the allowed pairs of slots).
  std::vector<std::pair<csp::Value, csp::Value>> before;
  for (csp::Value x = 0; x < slot_count; ++x)
    for (csp::Value y = x + 1; y < slot_count; ++y) before.emplace_back(x, y);
  model.add_allowed_pairs(slot_of[0], slot_of[3], before, "algebra before databases");
  // Step 4: the partial constraint (the model owns it).
  model.add_partial(std::make_unique<RoomCapacity>(slot_of));
  // Step 5: a global constraint, checked on complete timetables: every slot is used.
  model.add_global("every slot used", [slot_of](const csp::DomainView& domains) {
    std::array<bool, slot_count> used{};
    for (const csp::Variable exam : slot_of) used[domains.value(exam)] = true;
    return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
  });
  // Step 6: optionally the pruning version of the capacity rule.
  if (with_propagator) model.add_propagator(std::make_unique<RoomCapacityPropagator>(slot_of));
  return model;
}

// Step 7: solve. Options choose propagation, branching and orderings; the result carries the
// status, the stored solutions and the statistics.
csp::SolveResult solve_timetable(csp::Model& model) {
  csp::SolveOptions options;
  options.propagation = csp::Propagation::arc_consistency;
  options.variable_order = csp::VariableOrder::domain_over_degree;
  options.stored_solutions = 1;
  return csp::Solver(model).solve(options);
}

}  // namespace tutorial

// Step 8: test the model against an independent checker.
namespace {

bool timetable_is_valid(const csp::Solution& slots) {
  std::array<int, tutorial::slot_count> count{};
  for (const csp::Value slot : slots) ++count[slot];
  return std::all_of(count.begin(), count.end(),
                     [](int c) { return c >= 1 && c <= tutorial::rooms_per_slot; });
}

}  // namespace

TEST_CASE("tutorial: the exam timetable agrees with brute force", "[csp][tutorial]") {
  csp::Model model = tutorial::make_timetable(false);
  const std::vector<csp::Solution> expected =
      csp_test::brute_force_solutions(model, timetable_is_valid);
  REQUIRE(expected.size() > 0);
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    INFO(configuration.describe());
    CHECK(csp_test::sorted_solutions(model, configuration.options()) == expected);
  }
  const csp::SolveResult first = tutorial::solve_timetable(model);
  REQUIRE(first.solutions.size() == 1);
  CHECK(std::binary_search(expected.begin(), expected.end(), first.solutions[0]));
}

TEST_CASE("tutorial: the propagator gives the same timetables with fewer failures",
          "[csp][tutorial]") {
  csp::Model checking = tutorial::make_timetable(false);
  csp::Model pruning = tutorial::make_timetable(true);
  csp::Statistics checking_statistics;
  csp::Statistics pruning_statistics;
  csp::SolveOptions options;
  options.variable_order = csp::VariableOrder::input;
  CHECK(csp_test::sorted_solutions(checking, options, &checking_statistics) ==
        csp_test::sorted_solutions(pruning, options, &pruning_statistics));
  CHECK(pruning_statistics.failures < checking_statistics.failures);
}

TEST_CASE("tutorial: a solution's values are read by variable, stored or in the callback",
          "[csp][tutorial]") {
  csp::Model model = tutorial::make_timetable(false);
  // Step 2 declared one variable per exam, in order: exam e is the variable of index e.
  std::vector<csp::Variable> slot_of;
  for (std::uint32_t e = 0; e < tutorial::exams.size(); ++e) {
    slot_of.push_back(csp::Variable{e});
    REQUIRE(model.name(slot_of.back()) == tutorial::exams[e]);
  }
  // Step 7: the stored solution holds the value of variable x at x.index.
  std::vector<csp::Value> seen;
  csp::SolveOptions options;
  options.stored_solutions = 1;
  options.on_solution = [&](const csp::DomainView& domains) {
    for (const csp::Variable exam : slot_of) seen.push_back(domains.value(exam));
    return false;  // the first timetable is enough
  };
  const csp::SolveResult result = csp::Solver(model).solve(options);
  REQUIRE(result.solutions.size() == 1);
  const csp::Solution& timetable = result.solutions[0];
  std::vector<csp::Value> stored;
  for (const csp::Variable exam : slot_of) stored.push_back(timetable[exam.index]);
  CHECK(stored == seen);
  CHECK(timetable[slot_of[0].index] < timetable[slot_of[3].index]);  // algebra before databases
  for (const auto& [a, b] : tutorial::shared_students)
    CHECK(timetable[slot_of[a].index] != timetable[slot_of[b].index]);
}
