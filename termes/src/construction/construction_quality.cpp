#include "termes/construction/construction_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "optimization_methods.hpp"
#include "termes/construction/optimization.hpp"

namespace termes {

namespace {

// The measures from one visiting probability per location, given as (cell, P) pairs.
template <typename ForEachLocation>
ConstructionQuality quality_from_visits(const Structure& structure, std::uint32_t robots,
                                        ForEachLocation&& for_each_location) {
  ConstructionQuality q;
  q.smallest_visiting = std::numeric_limits<double>::infinity();
  double bottleneck = 0;
  std::size_t locations = 0;
  for_each_location([&](Index cell, double p) {
    ++locations;
    q.expected_trip_length += p;
    if (p < q.smallest_visiting) {
      q.smallest_visiting = p;
      q.rarest_location = cell;
    }
    const double demand = static_cast<double>(structure.height(cell));
    bottleneck = std::max(bottleneck, p > 0 ? demand / p : std::numeric_limits<double>::infinity());
  });
  if (locations == 0) q.smallest_visiting = 0;
  q.estimated_trips = std::max(static_cast<double>(structure.brick_count()), bottleneck);
  q.estimated_steps = q.estimated_trips * q.expected_trip_length / std::max(1u, robots);
  return q;
}

}  // namespace

ConstructionQuality construction_quality(const TransitionGraph& graph, const Structure& structure,
                                         std::span<const double> transition, std::uint32_t robots) {
  const std::vector<double> visiting = visiting_probabilities(graph, transition);
  return quality_from_visits(structure, robots, [&](auto&& visit) {
    for (std::size_t v = 0; v < graph.node_count(); ++v) visit(graph.location(v), visiting[v]);
  });
}

ConstructionQuality uniform_construction_quality(const Structure& s, const Map& map,
                                                 std::uint32_t robots) {
  // Kahn's algorithm over the traversable map edges, each location passing P / (its number of
  // traversable children) to each child: P of Sec. 8 for uniform choices. Written out rather
  // than topological_order_or_cycle over a filtered LocationGraph: exact's default objective
  // runs this on every candidate map, and the graph view, which evaluates the edge filter
  // (map and heights) in each of its passes, made exact 1.3 to 2 times slower on buildable
  // structures of 3,000 to 100,000 locations (termes-bench, 2026-12-17).
  std::vector<std::uint8_t> waiting(s.cell_count(), 0), children(s.cell_count(), 0);
  const auto walkable = [&](Index from, Index to) {
    return to != no_index && map.points(from, to) && s.traversable(from, to);
  };
  for (Index v = 0; v < s.cell_count(); ++v) {
    if (!s.is_location(v)) continue;
    for (const Direction d : all_directions) {
      const Index n = s.neighbour(v, d);
      if (!walkable(v, n)) continue;
      ++children[v];
      ++waiting[n];
    }
  }
  std::vector<double> visiting(s.cell_count(), 0.0);
  visiting[s.start()] = 1.0;
  std::vector<Index> order;
  order.reserve(s.location_count());
  for (Index v = 0; v < s.cell_count(); ++v)
    if (s.is_location(v) && waiting[v] == 0) order.push_back(v);
  for (std::size_t head = 0; head < order.size(); ++head) {
    const Index v = order[head];
    const double share = children[v] > 0 ? visiting[v] / children[v] : 0.0;
    for (const Direction d : all_directions) {
      const Index n = s.neighbour(v, d);
      if (!walkable(v, n)) continue;
      visiting[n] += share;
      if (--waiting[n] == 0) order.push_back(n);
    }
  }
  if (order.size() != s.location_count())
    throw std::invalid_argument(
        "uniform_construction_quality: the map has a cycle of traversable edges");
  return quality_from_visits(s, robots, [&](auto&& visit) {
    for (const Index v : order) visit(v, visiting[v]);
  });
}

ConstructionAssessment assess_construction(const Structure& structure, const Map& map,
                                           const AssessmentOptions& options) {
  ConstructionAssessment a;
  if (structure.location_count() > options.optimise_up_to_locations) {
    a.uniform = uniform_construction_quality(structure, map, options.robots);
    return a;
  }
  const TransitionGraph graph(structure, map);
  const TransitionProbabilities uniform = uniform_transition_probabilities(graph);
  a.uniform = construction_quality(graph, structure, uniform, options.robots);
  const VisitingObjective objective(graph, unit_demand(graph));
  OptimizationOptions optimization;
  optimization.method = OptimizationMethod::projected_gradient;
  optimization.max_iterations = options.optimisation_iterations;
  // The projected gradient without the entry point that can also run SLSQP: the compilers
  // link this file, and must not need NLopt (optimization_methods.hpp).
  const OptimizationResult result = optimization_detail::optimize_with(
      optimization_detail::run_projected_gradient, objective, uniform, optimization);
  a.uniform_objective = result.initial_objective;
  a.optimised_objective = result.objective;
  a.optimised = construction_quality(graph, structure, result.transition, options.robots);
  return a;
}

std::string describe(const ConstructionAssessment& a, const Structure& structure,
                     std::uint32_t robots) {
  const double bricks = std::max<double>(1, static_cast<double>(structure.brick_count()));
  const auto part = [&](const ConstructionQuality& q) {
    return fmt::format(
        "smallest P_i {:.2g}{}, trips of {:.1f} locations, about {:.2g} steps (per brick: {:.3g} "
        "trips, {:.3g} steps)",
        q.smallest_visiting,
        q.rarest_location == no_index ? std::string()
                                      : " at " + format_cell(structure, q.rarest_location),
        q.expected_trip_length, q.estimated_steps, q.estimated_trips / bricks,
        q.estimated_steps / bricks);
  };
  std::string out = fmt::format("construction ({} robots): uniform: {}", robots, part(a.uniform));
  if (a.optimised)
    out += fmt::format("; optimised (J {:.3g} -> {:.3g}): {}", a.uniform_objective,
                       a.optimised_objective, part(*a.optimised));
  return out;
}

}  // namespace termes
