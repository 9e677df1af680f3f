#include "termes/construction_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "termes/optimization.hpp"

namespace termes {

ConstructionQuality construction_quality(const TransitionGraph& graph, const Structure& structure,
                                         std::span<const double> transition,
                                         std::uint32_t robots) {
  ConstructionQuality q;
  const std::vector<double> visiting = visiting_probabilities(graph, transition);
  q.smallest_visiting = std::numeric_limits<double>::infinity();
  double bottleneck = 0;
  for (std::size_t v = 0; v < graph.node_count(); ++v) {
    const double p = visiting[v];
    q.expected_trip_length += p;
    const Index cell = graph.location(v);
    if (p < q.smallest_visiting) {
      q.smallest_visiting = p;
      q.rarest_location = cell;
    }
    const double demand = static_cast<double>(structure.height(cell));
    bottleneck = std::max(bottleneck, p > 0 ? demand / p : std::numeric_limits<double>::infinity());
  }
  if (graph.node_count() == 0) q.smallest_visiting = 0;
  q.estimated_trips = std::max(static_cast<double>(structure.brick_count()), bottleneck);
  q.estimated_steps = q.estimated_trips * q.expected_trip_length / std::max(1u, robots);
  return q;
}

ConstructionAssessment assess_construction(const Structure& structure, const Map& map,
                                           const AssessmentOptions& options) {
  ConstructionAssessment a;
  const TransitionGraph graph(structure, map);
  const TransitionProbabilities uniform = uniform_transition_probabilities(graph);
  a.uniform = construction_quality(graph, structure, uniform, options.robots);
  if (structure.location_count() > options.optimise_up_to_locations) return a;
  const VisitingObjective objective(graph, unit_demand(graph));
  OptimizationOptions optimization;
  optimization.method = OptimizationMethod::projected_gradient;
  optimization.max_iterations = options.optimisation_iterations;
  const OptimizationResult result = optimize_transition_probabilities(objective, uniform, optimization);
  a.uniform_objective = result.initial_objective;
  a.optimised_objective = result.objective;
  a.optimised = construction_quality(graph, structure, result.transition, options.robots);
  return a;
}

std::string describe(const ConstructionAssessment& a, const Structure& structure,
                     std::uint32_t robots) {
  const auto part = [&](const ConstructionQuality& q) {
    return fmt::format("smallest P_i {:.2g}{}, trips of {:.1f} locations, about {:.2g} steps",
                       q.smallest_visiting,
                       q.rarest_location == no_index
                           ? std::string()
                           : " at " + format_cell(structure, q.rarest_location),
                       q.expected_trip_length, q.estimated_steps);
  };
  std::string out =
      fmt::format("construction ({} robots): uniform: {}", robots, part(a.uniform));
  if (a.optimised)
    out += fmt::format("; optimised (J {:.3g} -> {:.3g}): {}", a.uniform_objective,
                       a.optimised_objective, part(*a.optimised));
  return out;
}

}  // namespace termes
