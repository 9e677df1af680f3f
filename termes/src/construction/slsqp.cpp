// SLSQP, the one method of optimization.hpp that needs NLopt, and the entry point that can run
// it (optimization_methods.hpp says why they are apart from the rest of optimization.cpp).
#include <algorithm>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "optimization_methods.hpp"
#include "termes/construction/optimization.hpp"

namespace termes {

namespace optimization_detail {

// SLSQP (Kraft 1988) through NLopt, as in Sec. 8: variables are the probabilities of edges whose
// tail has two or more outgoing edges; bounds [P_min, 1 - (k - 1) P_min]; one equality
// constraint per such tail.
MethodOutcome run_slsqp(const VisitingObjective& objective, const TransitionProbabilities& start,
                        const OptimizationOptions& options, Clock& clock) {
  const TransitionGraph& graph = objective.graph();
  std::vector<std::size_t> free_edges, tail_first;  // tail_first: offsets into free_edges
  for (std::size_t v = 0; v < graph.node_count(); ++v) {
    if (graph.out_degree(v) < 2) continue;
    tail_first.push_back(free_edges.size());
    for (std::size_t k = 0; k < graph.out_degree(v); ++k)
      free_edges.push_back(graph.first_edge(v) + k);
  }
  tail_first.push_back(free_edges.size());
  MethodOutcome outcome{start, 0, 0, "no free variables"};
  if (free_edges.empty()) return outcome;

  const std::size_t n = free_edges.size(), tails = tail_first.size() - 1;
  std::vector<double> x(n), lower(n), upper(n);
  for (std::size_t t = 0; t < tails; ++t)
    for (std::size_t k = tail_first[t]; k < tail_first[t + 1]; ++k) {
      const double degree = static_cast<double>(tail_first[t + 1] - tail_first[t]);
      lower[k] = options.min_probability;
      upper[k] = std::max(lower[k], 1.0 - (degree - 1.0) * options.min_probability);
      // The projected start can lie a rounding step outside [lower, upper], which NLopt refuses.
      x[k] = std::clamp(start[free_edges[k]], lower[k], upper[k]);
    }

  struct Context {
    const VisitingObjective& objective;
    const std::vector<std::size_t>& free_edges;
    const std::vector<std::size_t>& tail_first;
    const OptimizationOptions& options;
    Clock& clock;
    TransitionProbabilities full;
    std::vector<double> gradient;
    std::uint64_t evaluations = 0;
  } context{objective,
            free_edges,
            tail_first,
            options,
            clock,
            start,
            std::vector<double>(graph.edge_count()),
            0};

  const auto objective_function = [](unsigned count, const double* values, double* gradient,
                                     void* data) -> double {
    auto& c = *static_cast<Context*>(data);
    for (unsigned k = 0; k < count; ++k) c.full[c.free_edges[k]] = values[k];
    const double j = c.objective.value_and_gradient(c.full, c.gradient);
    if (gradient)
      for (unsigned k = 0; k < count; ++k) gradient[k] = c.gradient[c.free_edges[k]];
    ++c.evaluations;
    if (c.options.progress && c.clock.report_due())
      c.options.progress({c.evaluations, j, c.clock.seconds()});
    return j;
  };
  const auto sums_to_one = [](unsigned constraints, double* result, unsigned count,
                              const double* values, double* gradient, void* data) {
    auto& c = *static_cast<Context*>(data);
    if (gradient) std::fill(gradient, gradient + std::size_t{constraints} * count, 0.0);
    for (unsigned t = 0; t < constraints; ++t) {
      double sum = -1.0;
      for (std::size_t k = c.tail_first[t]; k < c.tail_first[t + 1]; ++k) {
        sum += values[k];
        if (gradient) gradient[std::size_t{t} * count + k] = 1.0;
      }
      result[t] = sum;
    }
  };

  nlopt::opt solver(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  solver.set_lower_bounds(lower);
  solver.set_upper_bounds(upper);
  solver.set_min_objective(objective_function, &context);
  solver.add_equality_mconstraint(sums_to_one, &context, std::vector<double>(tails, 1e-12));
  solver.set_ftol_rel(options.relative_tolerance);
  solver.set_xtol_rel(options.relative_tolerance);
  if (options.max_iterations > 0) solver.set_maxeval(static_cast<int>(options.max_iterations));
  if (options.time_limit_seconds > 0) solver.set_maxtime(options.time_limit_seconds);

  double final_value = 0;
  try {
    switch (solver.optimize(x, final_value)) {
      case nlopt::MAXEVAL_REACHED:
        outcome.stop_reason = "iteration limit";
        break;
      case nlopt::MAXTIME_REACHED:
        outcome.stop_reason = "time limit";
        break;
      default:
        outcome.stop_reason = "converged";
        break;
    }
  } catch (const nlopt::roundoff_limited&) {
    // SLSQP's line search cannot make progress at this precision: x is its best point.
    outcome.stop_reason = "converged (roundoff limited)";
  } catch (const std::runtime_error& e) {
    // NLopt reports "more than iter SQP iterations" and similar as generic failures; x holds
    // the last iterate, which the caller projects and compares with the start.
    outcome.stop_reason = fmt::format("slsqp stopped: {}", e.what());
  }
  for (std::size_t k = 0; k < n; ++k) outcome.transition[free_edges[k]] = x[k];
  outcome.evaluations = context.evaluations;
  outcome.iterations = context.evaluations;
  return outcome;
}

}  // namespace optimization_detail

OptimizationResult optimize_transition_probabilities(const VisitingObjective& objective,
                                                     std::span<const double> initial,
                                                     const OptimizationOptions& options) {
  using namespace optimization_detail;
  return optimize_with(
      options.method == OptimizationMethod::slsqp ? run_slsqp : run_projected_gradient, objective,
      initial, options);
}

}  // namespace termes
