#include "csp/solver.hpp"

#include <algorithm>
#include <chrono>

#include "engine.hpp"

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
    case SearchStatus::exhausted: return "exhausted";
    case SearchStatus::solution_limit: return "solution_limit";
    case SearchStatus::node_limit: return "node_limit";
    case SearchStatus::time_limit: return "time_limit";
    case SearchStatus::cancelled: return "cancelled";
    case SearchStatus::stopped_by_callback: return "stopped_by_callback";
  }
  return "unknown";
}

std::string_view to_string(Propagation propagation) {
  switch (propagation) {
    case Propagation::forward_checking: return "forward_checking";
    case Propagation::arc_consistency: return "arc_consistency";
  }
  return "unknown";
}

std::string_view to_string(Branching branching) {
  switch (branching) {
    case Branching::binary: return "binary";
    case Branching::d_way: return "d_way";
  }
  return "unknown";
}

std::string_view to_string(VariableOrder order) {
  switch (order) {
    case VariableOrder::input: return "input";
    case VariableOrder::smallest_domain: return "smallest_domain";
    case VariableOrder::domain_over_degree: return "domain_over_degree";
    case VariableOrder::custom: return "custom";
  }
  return "unknown";
}

std::string_view to_string(ValueOrder order) {
  switch (order) {
    case ValueOrder::ascending: return "ascending";
    case ValueOrder::descending: return "descending";
    case ValueOrder::least_constraining: return "least_constraining";
    case ValueOrder::custom: return "custom";
  }
  return "unknown";
}

Solver::Solver(Model& model) : model_(model) {}
Solver::~Solver() = default;

SolveResult Solver::solve(const SolveOptions& options) {
  if (!engine_) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    const detail::BuildCheck check = [&] {
      if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed))
        throw detail::BuildInterrupted{SearchStatus::cancelled};
      if (elapsed() >= options.limits.seconds)
        throw detail::BuildInterrupted{SearchStatus::time_limit};
    };
    try {
      engine_ = std::make_unique<detail::Engine>(model_, check);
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
    SolveResult result = engine_->solve(remaining);
    result.statistics.seconds += build_seconds;
    return result;
  }
  return engine_->solve(options);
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
