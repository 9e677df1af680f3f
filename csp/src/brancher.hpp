#pragma once
// Internal: branching, after Gecode's branchers. A brancher decides how the search splits a node
// (choice), into how many alternatives, and applies one of them to the kernel (commit); the
// search engine (search.hpp) only keeps the choices on its stack and backtracks.
//
// The implementations: BinaryBrancher (x = v, then x != v: Gecode's branching) and DWayBrancher
// (x = v1, x = v2, ...: classic backtracking). Both take their variable from a
// csp::VariableOrdering and their values from a ValueSelection, where the least-constraining
// value order (which needs the kernel's support tables) is one csp::ValueOrdering among others.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "csp/ordering.hpp"
#include "csp/solver.hpp"
#include "kernel.hpp"

namespace csp::detail {

/// How a node is split: a plain record, kept by the search on its stack of choice points.
struct Choice {
  std::uint32_t var = 0;           ///< the variable branched on
  std::uint32_t alternatives = 0;  ///< number of children, >= 2
  std::uint32_t first_value = 0;   ///< d-way: this choice's values start here in the brancher
  Value value = 0;                 ///< binary: the value of the alternatives x = v and x != v
};

class Brancher {
 public:
  virtual ~Brancher() = default;
  /// How to split the current node; called only when some variable is unfixed.
  virtual Choice choice() = 0;
  /// Applies alternative `alternative` (0 <= alternative < choice.alternatives) of `choice` to
  /// the kernel's domains; false on a wipe-out. The search has restored the domains of the node
  /// of the choice before the call.
  virtual bool commit(const Choice& choice, std::uint32_t alternative) = 0;
  /// The search is done with `choice` (its alternatives are tried, or the search stops); choices
  /// are released newest first.
  virtual void release(const Choice& choice) { static_cast<void>(choice); }
};

/// The values of a variable in the order of SolveOptions::value_order.
class ValueSelection {
 public:
  /// Throws std::invalid_argument when the order is custom but no ordering is given.
  ValueSelection(Kernel& kernel, const SolveOptions& options);
  ~ValueSelection();
  /// The first value in that order (cheap for ascending and descending).
  Value first(std::uint32_t var);
  /// Appends the current domain of `var`, in that order, to `values`.
  void append_ordered(std::uint32_t var, std::vector<Value>& values);

 private:
  Kernel& kernel_;
  ValueOrder order_;
  std::unique_ptr<ValueOrdering> least_constraining_;
  ValueOrdering* ordering_ = nullptr;  // custom or least-constraining
  std::vector<Value> scratch_;         // first(): the ordered values
  std::vector<Value> sorted_;          // the check that a custom order permutes the domain
};

/// The brancher of `options.branching` over `ordering` and the value order of `options`.
std::unique_ptr<Brancher> make_brancher(Kernel& kernel, VariableOrdering& ordering,
                                        const SolveOptions& options);

}  // namespace csp::detail
