#pragma once
// Shared helpers of the csp tests: the matrix of solver configurations and a brute-force
// enumerator that serves as the independent checker of the engine.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "csp/csp.hpp"

namespace csp_test {

/// The number of solutions of N-Queens, indexed by N for N = 1..10 (entry 0 is not used).
inline constexpr std::uint64_t queens_solutions[] = {0, 1, 0, 0, 2, 10, 4, 40, 92, 352, 724};

/// One combination of the solver's search settings.
struct Configuration {
  csp::Propagation propagation = csp::Propagation::forward_checking;
  csp::VariableOrder ordering = csp::VariableOrder::smallest_domain;
  csp::Branching branching = csp::Branching::binary;
  csp::ValueOrder values = csp::ValueOrder::ascending;
  bool root_arc_consistency = false;

  csp::SolveOptions options() const;
  std::string describe() const;
};

/// Every propagation x built-in variable ordering x branching (ascending values), plus forward
/// checking with root AC-3, when `with_value_orders` also every value order.
std::vector<Configuration> all_configurations(bool with_value_orders);

/// A checker of complete assignments, independent of the engine.
using SolutionChecker = std::function<bool(const csp::Solution&)>;

/// Every assignment of the initial domains of `model` that satisfies all binary constraints of
/// the model (evaluated with BinaryConstraint::allows) and `extra_check`; in lexicographic order.
std::vector<csp::Solution> brute_force_solutions(const csp::Model& model,
                                                 const SolutionChecker& extra_check);

/// All solutions found by a solve with `options` (stored), sorted.
std::vector<csp::Solution> sorted_solutions(csp::Model& model, csp::SolveOptions options,
                                            csp::Statistics* statistics = nullptr);

/// The values of a complete assignment seen through a DomainView (all variables fixed).
csp::Solution read_assignment(const csp::DomainView& domains);

}  // namespace csp_test
