// Optimising the transition probabilities of a map (Sec. 8 of Deng, Hua, Napp, Petersen):
//     minimise J(p)  subject to  p_e >= min_probability > 0  for every traversable edge e,
//                               sum of p_e over the outgoing edges of each location = 1,
// (P_start = 1 holds by construction of the visiting probabilities), where J is a
// VisitingObjective. Two methods, both with exact gradients from the adjoint (probabilities.hpp):
// - slsqp: NLopt's SLSQP, as in the paper. Its quasi-Newton matrix is dense in the free
//   variables, so time grows like their cube and memory like their square: a few thousand edges.
// - projected_gradient: gradient steps projected onto each location's simplex, for 10^5 edges
//   and more: O(edges) per iteration.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "termes/construction/probabilities.hpp"

namespace termes {

enum class OptimizationMethod {
  slsqp,               // NLopt LD_SLSQP with the equality constraints and bounds as given
  projected_gradient,  // preconditioned projected gradient with Armijo backtracking (monotone)
};
const char* to_string(OptimizationMethod method);
std::optional<OptimizationMethod> optimization_method_from_string(std::string_view name);

// Free variables above which `termes optimize` prefers projected_gradient. Measured (2-core AMD
// EPYC, docs/results.md): SLSQP takes about 0.2 s per iteration at 392 free variables (15 x 15,
// 2 minutes in all) and 2.4 s at 722 (20 x 20): worse than cubic.
inline constexpr std::size_t slsqp_variable_limit = 500;
// Free variables: edges of locations with two or more outgoing edges (a single edge has p = 1).
std::size_t free_variable_count(const TransitionGraph& graph);

struct OptimizationProgress {
  std::uint64_t iterations = 0;
  double objective = 0;
  double seconds = 0;
};

struct OptimizationOptions {
  OptimizationMethod method = OptimizationMethod::slsqp;
  double min_probability = 0.01;        // P_min of Sec. 8: every edge stays in use
  std::uint64_t max_iterations = 2000;  // objective evaluations (SLSQP) / gradient steps
  double time_limit_seconds = 0;        // 0: no limit
  // Stop when an iteration improves J by less than this fraction of J (and, for SLSQP, when
  // it changes p by less than this fraction).
  double relative_tolerance = 1e-9;
  // Called about every 0.2 s; may be empty.
  std::function<void(const OptimizationProgress&)> progress;
};

struct OptimizationResult {
  TransitionProbabilities transition;  // always feasible (constraint_violation ~ 1e-15)
  double initial_objective = 0;        // J of the (projected) starting point
  double objective = 0;                // J(transition) <= initial_objective
  std::uint64_t iterations = 0;        // as counted by max_iterations
  std::uint64_t evaluations = 0;       // objective and gradient evaluations
  double seconds = 0;
  std::string stop_reason;  // e.g. "converged", "iteration limit", "time limit"
};

// Projects p onto the feasible set, location by location: the Euclidean projection onto
// { x : x_e >= min_probability, sum x_e = 1 } (Held, Wolfe, Crowder 1974 / Duchi et al. 2008:
// sort, find the threshold). Throws std::invalid_argument if min_probability is not in
// (0, largest_feasible_min_probability].
TransitionProbabilities project_onto_constraints(const TransitionGraph& graph,
                                                 std::span<const double> transition,
                                                 double min_probability);

// Minimises the objective from `initial` (projected onto the constraints first; e.g. the uniform
// baseline). The result is feasible and never worse than the projected start: if a method ends
// worse (SLSQP may stop at an infeasible point that projects badly), the start is returned.
// Throws std::invalid_argument for an infeasible min_probability or a size mismatch.
OptimizationResult optimize_transition_probabilities(const VisitingObjective& objective,
                                                     std::span<const double> initial,
                                                     const OptimizationOptions& options = {});

}  // namespace termes
