#include "csp/solver.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "brancher.hpp"
#include "kernel.hpp"
#include "search.hpp"
#include "variable_orderings.hpp"

namespace csp {

Statistics& Statistics::operator+=(const Statistics& other) {
  nodes += other.nodes;
  failures += other.failures;
  backtracks += other.backtracks;
  solutions += other.solutions;
  revisions += other.revisions;
  constraint_checks += other.constraint_checks;
  propagator_runs += other.propagator_runs;
  max_depth = std::max(max_depth, other.max_depth);
  seconds += other.seconds;
  return *this;
}

std::string_view to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::exhausted:
      return "exhausted";
    case SearchStatus::solution_limit:
      return "solution_limit";
    case SearchStatus::node_limit:
      return "node_limit";
    case SearchStatus::time_limit:
      return "time_limit";
    case SearchStatus::cancelled:
      return "cancelled";
    case SearchStatus::stopped_by_callback:
      return "stopped_by_callback";
  }
  return "unknown";
}

std::string_view to_string(Propagation propagation) {
  switch (propagation) {
    case Propagation::forward_checking:
      return "forward_checking";
    case Propagation::arc_consistency:
      return "arc_consistency";
  }
  return "unknown";
}

std::string_view to_string(Branching branching) {
  switch (branching) {
    case Branching::binary:
      return "binary";
    case Branching::d_way:
      return "d_way";
  }
  return "unknown";
}

std::string_view to_string(VariableOrder order) {
  switch (order) {
    case VariableOrder::input:
      return "input";
    case VariableOrder::smallest_domain:
      return "smallest_domain";
    case VariableOrder::domain_over_degree:
      return "domain_over_degree";
    case VariableOrder::custom:
      return "custom";
  }
  return "unknown";
}

std::string_view to_string(ValueOrder order) {
  switch (order) {
    case ValueOrder::ascending:
      return "ascending";
    case ValueOrder::descending:
      return "descending";
    case ValueOrder::least_constraining:
      return "least_constraining";
    case ValueOrder::custom:
      return "custom";
  }
  return "unknown";
}

namespace {

// One solve on a built kernel: the variable ordering, the brancher and the search engine of
// `options`, then the trail undone (so that propagators end in their initial state).
SolveResult solve_on(detail::Kernel& kernel, const Model& model, const SolveOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  std::unique_ptr<VariableOrdering> builtin_ordering;
  VariableOrdering* ordering = options.custom_variable_ordering;
  if (options.variable_order == VariableOrder::custom) {
    if (ordering == nullptr) {
      throw std::invalid_argument(
          "csp::Solver::solve: variable_order is custom but "
          "custom_variable_ordering is null");
    }
  } else {
    builtin_ordering = detail::make_builtin_ordering(options.variable_order, model);
    ordering = builtin_ordering.get();
  }
  const std::unique_ptr<detail::Brancher> brancher =
      detail::make_brancher(kernel, *ordering, options);
  if (!(options.limits.seconds >= 0.0))
    throw std::invalid_argument("csp::Solver::solve: the time limit must be >= 0 seconds");
  kernel.reset(*ordering);
  SolveResult result;
  try {
    ordering->start(kernel.domains());
    detail::SearchEngine(kernel, *brancher, options, start_time).run(result);
  } catch (...) {
    kernel.undo_to(0);
    throw;
  }
  kernel.undo_to(0);
  result.statistics = kernel.statistics();
  result.statistics.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace

Solver::Solver(Model& model) : model_(model) {}
Solver::~Solver() = default;

SolveResult Solver::solve(const SolveOptions& options) {
  if (!kernel_) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(Clock::now() - start).count();
    };
    const detail::BuildCheck check = [&] {
      if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed))
        throw detail::BuildInterrupted{SearchStatus::cancelled};
      if (elapsed() >= options.limits.seconds)
        throw detail::BuildInterrupted{SearchStatus::time_limit};
    };
    try {
      kernel_ = std::make_unique<detail::Kernel>(model_, check);
    } catch (const detail::BuildInterrupted& stopped) {
      SolveResult result;
      result.status = stopped.status;
      result.statistics.seconds = elapsed();
      return result;
    }
    // The building counts against the time limit of this first solve.
    const double build_seconds = elapsed();
    SolveOptions remaining = options;
    remaining.limits.seconds = std::max(0.0, options.limits.seconds - build_seconds);
    SolveResult result = solve_on(*kernel_, model_, remaining);
    result.statistics.seconds += build_seconds;
    return result;
  }
  return solve_on(*kernel_, model_, options);
}

SolveResult find_first(Model& model, SolveOptions options) {
  options.limits.solutions = 1;
  options.stored_solutions = std::max<std::uint64_t>(options.stored_solutions, 1);
  return Solver(model).solve(options);
}

SolveResult find_all(Model& model, SolveOptions options) {
  options.stored_solutions = std::numeric_limits<std::uint64_t>::max();
  return Solver(model).solve(options);
}

SolveResult count_solutions(Model& model, SolveOptions options) {
  options.stored_solutions = 0;
  return Solver(model).solve(options);
}

}  // namespace csp
