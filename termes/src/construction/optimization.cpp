#include "termes/construction/optimization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimization_methods.hpp"

namespace termes {

const char* to_string(OptimizationMethod method) {
  switch (method) {
    case OptimizationMethod::slsqp:
      return "slsqp";
    case OptimizationMethod::projected_gradient:
      return "gradient";
  }
  return "?";
}

std::optional<OptimizationMethod> optimization_method_from_string(std::string_view name) {
  for (const OptimizationMethod m :
       {OptimizationMethod::slsqp, OptimizationMethod::projected_gradient})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::size_t free_variable_count(const TransitionGraph& graph) {
  std::size_t count = 0;
  for (std::size_t v = 0; v < graph.node_count(); ++v)
    if (graph.out_degree(v) >= 2) count += graph.out_degree(v);
  return count;
}

namespace {

void require_feasible_bound(const TransitionGraph& graph, double min_probability) {
  const double largest = largest_feasible_min_probability(graph);
  if (!(min_probability > 0) || min_probability > largest)
    throw std::invalid_argument(fmt::format(
        "the minimum transition probability must be in (0, {}] for this map (a location has {} "
        "outgoing edges), got {}",
        largest, static_cast<int>(std::lround(1.0 / largest)), min_probability));
}

// Euclidean projection of x onto { y : y_k >= low, sum y_k = 1 }: shift by `low`, project onto
// the simplex of total 1 - n * low by the sort-and-threshold rule, shift back.
void project_block(std::span<double> x, double low) {
  const std::size_t n = x.size();
  if (n == 1) {
    x[0] = 1.0;
    return;
  }
  const double total = 1.0 - static_cast<double>(n) * low;
  if (total <= 0) {  // min_probability = 1 / n leaves a single point
    std::fill(x.begin(), x.end(), low);
    return;
  }
  double sorted[8];
  std::vector<double> large;
  double* u = sorted;
  if (n > 8) {
    large.resize(n);
    u = large.data();
  }
  for (std::size_t k = 0; k < n; ++k) u[k] = x[k] - low;
  std::sort(u, u + n, [](double a, double b) { return a > b; });
  double prefix = 0, threshold = 0;
  for (std::size_t k = 0; k < n; ++k) {
    prefix += u[k];
    const double candidate = (prefix - total) / static_cast<double>(k + 1);
    if (u[k] - candidate > 0) threshold = candidate;
  }
  std::size_t largest = 0;
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = low + std::max(x[k] - low - threshold, 0.0);
    sum += x[k];
    if (x[k] > x[largest]) largest = k;
  }
  // Cancellation in x - threshold can leave the sum off by many ulps for far-away x; the
  // largest entry absorbs the residue (it stays far above `low`).
  x[largest] += 1.0 - sum;
}

}  // namespace

namespace optimization_detail {

// Projected gradient in the metric that scales the simplex of tail j by 1 / P_j: the step on
// edge j->i is then dJ/dp_ji / P_j = lambda_i, which does not vanish at rarely visited locations
// (plain gradients there are tiny, because dJ/dp_ji = P_j lambda_i). The scaling is one number per
// simplex, so the Euclidean projection onto each simplex is still the right one and every step
// is a descent step. Armijo backtracking keeps J monotone; the step grows after each success.
MethodOutcome run_projected_gradient(const VisitingObjective& objective,
                                     const TransitionProbabilities& start,
                                     const OptimizationOptions& options, Clock& clock) {
  const TransitionGraph& graph = objective.graph();
  const std::size_t edges = graph.edge_count();
  MethodOutcome outcome{start, 0, 0, "converged"};
  TransitionProbabilities& p = outcome.transition;
  std::vector<double> gradient(edges), visiting(graph.node_count());
  std::vector<double> candidate_gradient(edges), candidate_visiting(graph.node_count());
  TransitionProbabilities candidate(edges);
  double evaluation_seconds = clock.seconds();
  double value = objective.value_and_gradient(p, gradient, visiting);
  evaluation_seconds = clock.seconds() - evaluation_seconds;
  const double initial_value = value;
  outcome.evaluations = 1;
  // One evaluation takes about 0.4 s at 4 x 10^6 locations, and a line search may need many:
  // one is started only if it can end before the limit, judged by the last one (the last
  // accepted point is kept).
  const auto time_for_an_evaluation = [&] {
    return options.time_limit_seconds <= 0 ||
           clock.seconds() + evaluation_seconds < options.time_limit_seconds;
  };
  constexpr double sufficient_decrease = 1e-4;
  constexpr int patience = 5;  // consecutive tiny improvements before declaring convergence
  double step = 1.0;
  int tiny_improvements = 0;
  while (true) {
    if (options.max_iterations > 0 && outcome.iterations >= options.max_iterations) {
      outcome.stop_reason = "iteration limit";
      break;
    }
    if (!time_for_an_evaluation()) {
      outcome.stop_reason = "time limit";
      break;
    }
    bool accepted = false;
    bool out_of_time = false;
    double candidate_value = value;
    while (step > 1e-30) {
      if (!time_for_an_evaluation()) {
        out_of_time = true;
        break;
      }
      for (std::size_t v = 0; v < graph.node_count(); ++v) {
        const std::size_t begin = graph.first_edge(v), degree = graph.out_degree(v);
        if (degree == 0) continue;
        const double scale = visiting[v] > 0 ? step / visiting[v] : 0.0;
        for (std::size_t e = begin; e < begin + degree; ++e)
          candidate[e] = p[e] - scale * gradient[e];
        project_block({candidate.data() + begin, degree}, options.min_probability);
      }
      double predicted = 0;  // g . (candidate - p) <= 0
      for (std::size_t e = 0; e < edges; ++e) predicted += gradient[e] * (candidate[e] - p[e]);
      const double evaluation_start = clock.seconds();
      candidate_value =
          objective.value_and_gradient(candidate, candidate_gradient, candidate_visiting);
      evaluation_seconds = clock.seconds() - evaluation_start;
      ++outcome.evaluations;
      if (predicted < 0 && candidate_value <= value + sufficient_decrease * predicted) {
        accepted = true;
        break;
      }
      if (predicted >= 0) break;  // projected gradient is zero: a stationary point
      step *= 0.5;
    }
    if (out_of_time) {
      outcome.stop_reason = "time limit";
      break;
    }
    ++outcome.iterations;
    if (!accepted) {
      outcome.stop_reason = "converged (no descent step)";
      break;
    }
    // Barzilai-Borwein step for the next iteration, in the same metric: with s = p' - p and
    // y = g' - g, step = (s^T diag(P) s) / (s^T y); doubling the last step if the curvature
    // estimate is not positive.
    double s_metric_s = 0, s_y = 0;
    for (std::size_t e = 0; e < edges; ++e) {
      const double s_e = candidate[e] - p[e];
      s_metric_s += s_e * s_e * visiting[graph.edge_tail(e)];
      s_y += s_e * (candidate_gradient[e] - gradient[e]);
    }
    const double improvement = value - candidate_value;
    p.swap(candidate);
    gradient.swap(candidate_gradient);
    visiting.swap(candidate_visiting);
    value = candidate_value;
    const bool tiny =
        improvement <= options.relative_tolerance * value ||
        value <= options.relative_tolerance * options.relative_tolerance * initial_value;
    tiny_improvements = tiny ? tiny_improvements + 1 : 0;
    if (tiny_improvements >= patience) break;
    step = s_y > 0 ? std::clamp(s_metric_s / s_y, 1e-12, 1e12) : std::min(step * 2.0, 1e12);
    if (options.progress && clock.report_due())
      options.progress({outcome.iterations, value, clock.seconds()});
  }
  return outcome;
}

}  // namespace optimization_detail

TransitionProbabilities project_onto_constraints(const TransitionGraph& graph,
                                                 std::span<const double> transition,
                                                 double min_probability) {
  require_feasible_bound(graph, min_probability);
  if (transition.size() != graph.edge_count())
    throw std::invalid_argument(fmt::format("expected {} transition probabilities, got {}",
                                            graph.edge_count(), transition.size()));
  TransitionProbabilities projected(transition.begin(), transition.end());
  for (std::size_t v = 0; v < graph.node_count(); ++v)
    if (graph.out_degree(v) > 0)
      project_block({projected.data() + graph.first_edge(v), graph.out_degree(v)}, min_probability);
  return projected;
}

namespace optimization_detail {

OptimizationResult optimize_with(Method method, const VisitingObjective& objective,
                                 std::span<const double> initial,
                                 const OptimizationOptions& options) {
  Clock clock;
  const TransitionGraph& graph = objective.graph();
  const TransitionProbabilities start =
      project_onto_constraints(graph, initial, options.min_probability);
  OptimizationResult result;
  result.initial_objective = objective.value(start);
  MethodOutcome outcome = method(objective, start, options, clock);
  // SLSQP may end slightly off its equality constraints; the projection restores them exactly.
  result.transition = project_onto_constraints(graph, outcome.transition, options.min_probability);
  result.objective = objective.value(result.transition);
  if (!(result.objective <= result.initial_objective)) {
    result.transition = start;
    result.objective = result.initial_objective;
    outcome.stop_reason += "; no improvement, kept the start";
  }
  result.iterations = outcome.iterations;
  result.evaluations = outcome.evaluations + 2;
  result.stop_reason = std::move(outcome.stop_reason);
  result.seconds = clock.seconds();
  return result;
}

}  // namespace optimization_detail

}  // namespace termes
