#pragma once
// csp::Solver: iterative depth-first search with a trail, propagation, limits and statistics.
//
// Inside, three parts (csp/src): a propagation kernel (domains, trail, binary arcs and
// propagators run to a fixpoint), branchers (how a node is split: csp::Branching), and a search
// engine: chronological backtracking written as a loop over an explicit stack of choice points
// (no recursion, so a search 10^6 decisions deep needs no call stack). Every domain change and
// every propagator's undo token is recorded on the trail and undone on backtrack, so no node
// copies the domains.

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "csp/domain_view.hpp"
#include "csp/model.hpp"
#include "csp/ordering.hpp"

namespace csp {

/// How binary constraints are propagated during search.
enum class Propagation {
  /// Forward checking (Haralick & Elliott 1980): when a variable becomes fixed - by a decision
  /// or by propagation - the values of its neighbours that conflict with it are removed. This is
  /// the strength of Gecode's binary disequality propagators, which wake on assignment.
  forward_checking,
  /// MAC, maintaining arc consistency (Sabin & Freuder 1994): AC-3 (Mackworth 1977) with a queue
  /// of arcs, run at the root and after every decision; an arc is revised whenever its source's
  /// domain shrinks.
  arc_consistency,
};

/// How a node is split into children.
enum class Branching {
  /// Two children: x = v, then x != v; after the refutation x != v the variable ordering chooses
  /// again (possibly another variable). This is Gecode's branching; with forward checking,
  /// smallest domain first and ascending values it reproduces Gecode's node and failure counts
  /// exactly (N-Queens 12: 232163 nodes, 101882 failures).
  binary,
  /// One child per value: x = v1, x = v2, ... in the value order (classic d-way backtracking).
  /// With forward checking and smallest domain first it fails exactly as often as `binary` (a
  /// refutation x != v that leaves two or more values wakes nothing, and x stays the smallest
  /// domain) but explores fewer nodes (N-Queens 12: 207037): a variable with k values has k
  /// children instead of 2(k-1) nodes (k-1 assignments and k-1 refutations).
  d_way,
};

/// Search stops when one of these is reached. Defaults: unlimited. The node limit is exact (the
/// search explores exactly `nodes` nodes if the tree is larger); the clock is read every 64 nodes.
struct Limits {
  std::uint64_t nodes = std::numeric_limits<std::uint64_t>::max();      ///< nodes explored
  double seconds = std::numeric_limits<double>::infinity();             ///< wall-clock time
  std::uint64_t solutions = std::numeric_limits<std::uint64_t>::max();  ///< solutions found
};

/// Called on each solution (every variable fixed: read them with domains.value(x)).
/// Return true to continue the search, false to stop it.
using SolutionCallback = std::function<bool(const DomainView& domains)>;

/// A solution: the value of every variable, indexed by Variable::index.
using Solution = std::vector<Value>;

/// One plain options struct for every solve (cf. Gecode's Search::Options).
struct SolveOptions {
  Propagation propagation = Propagation::forward_checking;
  /// Run AC-3 once at the root before the search (always done with arc_consistency).
  bool root_arc_consistency = false;
  Branching branching = Branching::binary;
  VariableOrder variable_order = VariableOrder::smallest_domain;
  ValueOrder value_order = ValueOrder::ascending;
  /// Required when variable_order / value_order is `custom`; not owned, must outlive the solve.
  VariableOrdering* custom_variable_ordering = nullptr;
  ValueOrdering* custom_value_ordering = nullptr;
  Limits limits;
  /// Checked at every node; set it (from any thread) to stop the search.
  const std::atomic<bool>* cancel = nullptr;
  SolutionCallback on_solution;
  /// Asked every 64 nodes, when the clock is read (may be empty): true stops the search with
  /// stopped_by_callback. For stop conditions the engine does not know, e.g. a memory limit.
  std::function<bool()> should_stop;
  /// How many solutions to keep in SolveResult::solutions (the first ones found).
  std::uint64_t stored_solutions = 0;
};

/// Search statistics; they can be added up (operator+=).
struct Statistics {
  /// Search-tree nodes explored, the root included (Gecode's convention).
  std::uint64_t nodes = 0;
  /// Failed nodes: a domain wipe-out or a failing propagator (a rejecting partial constraint
  /// and a complete assignment violating a global constraint included).
  std::uint64_t failures = 0;
  /// Returns to a choice point to try its next alternative (for binary branching: refutations
  /// x != v; for d-way: values after the first).
  std::uint64_t backtracks = 0;
  std::uint64_t solutions = 0;
  /// Arc revisions (forward-checking steps and AC-3 revise calls).
  std::uint64_t revisions = 0;
  /// Constraint checks: support-table rows read or binary predicates evaluated, plus the fixed
  /// variables handed to propagators by Pruner::next_fixed (one per partial-constraint call).
  std::uint64_t constraint_checks = 0;
  /// Runs of Propagator::propagate (global checks included).
  std::uint64_t propagator_runs = 0;
  /// Largest number of decisions on the search stack at once.
  std::uint64_t max_depth = 0;
  double seconds = 0.0;

  Statistics& operator+=(const Statistics& other);
};

/// Why a solve ended.
enum class SearchStatus {
  exhausted,            ///< the whole search tree was explored: all solutions were found
  solution_limit,       ///< Limits::solutions reached
  node_limit,           ///< Limits::nodes reached
  time_limit,           ///< Limits::seconds reached
  cancelled,            ///< SolveOptions::cancel was set
  stopped_by_callback,  ///< SolveOptions::on_solution returned false or should_stop true
};

std::string_view to_string(SearchStatus status);
std::string_view to_string(Propagation propagation);
std::string_view to_string(Branching branching);
std::string_view to_string(VariableOrder order);
std::string_view to_string(ValueOrder order);

struct SolveResult {
  SearchStatus status = SearchStatus::exhausted;
  std::vector<Solution> solutions;  ///< at most SolveOptions::stored_solutions of them
  Statistics statistics;

  /// True when the search space was explored completely, so statistics.solutions is the exact
  /// number of solutions (and 0 proves the model unsatisfiable).
  bool complete() const noexcept { return status == SearchStatus::exhausted; }
};

/// Compiles a model (support tables, watch lists) and solves it. The model must outlive the
/// solver and must not change after the solver is built. solve() may be called repeatedly.
/// The library never prints and never exits; errors are thrown (std::invalid_argument for
/// inconsistent options, std::logic_error for a misbehaving custom ordering).
class Solver {
 public:
  explicit Solver(Model& model);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// The first call builds the solver's data structures (support tables, watch lists: about a
  /// second for 10^6 variables) under this call's time limit and cancellation; if they stop it,
  /// the result is time_limit or cancelled with no node explored.
  SolveResult solve(const SolveOptions& options = {});

 private:
  Model& model_;
  std::unique_ptr<detail::Kernel> kernel_;
};

/// Conveniences: the first solution (stored), all solutions (stored), or only their number.
SolveResult find_first(Model& model, SolveOptions options = {});
SolveResult find_all(Model& model, SolveOptions options = {});
SolveResult count_solutions(Model& model, SolveOptions options = {});

}  // namespace csp
