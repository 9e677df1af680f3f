#include "termes/construction/probabilities.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/model/grid.hpp"

namespace termes {

namespace {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// I - T for the given p: the graph's pattern with -p_e in edge e's slot (the unit diagonal is
// implicit: every solve below uses a Unit triangular view).
SparseRowMatrix identity_minus_transitions(const TransitionGraph& graph,
                                           std::span<const double> transition) {
  if (transition.size() != graph.edge_count())
    throw std::invalid_argument(fmt::format("expected {} transition probabilities, got {}",
                                            graph.edge_count(), transition.size()));
  SparseRowMatrix m = graph.pattern();
  double* values = m.valuePtr();
  for (std::size_t e = 0; e < transition.size(); ++e) values[e] = -transition[e];
  return m;
}

std::vector<double> solve_visiting(const TransitionGraph& graph, const SparseRowMatrix& m) {
  Eigen::VectorXd visiting = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(graph.node_count()));
  visiting[static_cast<Eigen::Index>(graph.start_node())] = 1.0;
  // (I - T)^T P = e_start: lower unit triangular in topological order (forward substitution).
  m.transpose().triangularView<Eigen::UnitLower>().solveInPlace(visiting);
  return {visiting.data(), visiting.data() + visiting.size()};
}

}  // namespace

void require_structure_and_map(const Structure& structure, const Map& map) {
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw std::invalid_argument(problem);
  if (map.rows() != structure.rows() || map.cols() != structure.cols())
    throw std::invalid_argument(fmt::format("the map is {} x {} but the structure is {} x {}",
                                            map.rows(), map.cols(), structure.rows(),
                                            structure.cols()));
}

TransitionGraph::TransitionGraph(const Structure& structure, const Map& map) {
  require_structure_and_map(structure, map);
  const std::size_t cells = structure.cell_count();
  const auto walks = [&](Index from, Index to) {
    return structure.traversable(from, to) && map.points(from, to);
  };

  // Kahn's algorithm over traversable edges, the start first so that it gets node 0 in a valid
  // map (where it is the only source, Property 4).
  TopologicalOrderOrCycle sorted = topological_order_or_cycle(
      LocationGraph(structure, AnyLocation{},
                    [&walks](Index from, Direction, Index to) { return walks(from, to); }),
      ReadyOrder::first_in_first_out, structure.start());
  // The walk back from the unordered location of smallest index repeats first at
  // sorted.cycle.back().
  if (!sorted.acyclic())
    throw std::invalid_argument(
        fmt::format("the traversable map edges contain a directed cycle through {} (Property 1)",
                    format_cell(structure, sorted.cycle.back())));

  locations_ = std::move(sorted.order);
  node_of_cell_.assign(cells, no_node);
  for (std::size_t v = 0; v < locations_.size(); ++v) node_of_cell_[locations_[v]] = v;
  start_node_ = node_of_cell_[structure.start()];
  for (const Index e : structure.exits()) exit_nodes_.push_back(node_of_cell_[e]);

  first_edge_.reserve(locations_.size() + 1);
  first_edge_.push_back(0);
  for (std::size_t v = 0; v < locations_.size(); ++v) {
    std::size_t heads[4];
    std::size_t count = 0;
    for (const Direction d : all_directions) {
      const Index n = structure.neighbour(locations_[v], d);
      if (n != no_index && walks(locations_[v], n)) heads[count++] = node_of_cell_[n];
    }
    // Insertion sort: at most four heads (std::sort here trips a false -Warray-bounds in GCC 12).
    for (std::size_t k = 1; k < count; ++k)
      for (std::size_t j = k; j > 0 && heads[j - 1] > heads[j]; --j)
        std::swap(heads[j - 1], heads[j]);
    for (std::size_t k = 0; k < count; ++k) {
      edge_tails_.push_back(v);
      edge_heads_.push_back(heads[k]);
    }
    first_edge_.push_back(edge_heads_.size());
  }

  // Map distance to the exits: in reverse topological order every head is done before its tail.
  exit_distance_.assign(locations_.size(), unreachable);
  for (const std::size_t x : exit_nodes_) exit_distance_[x] = 0;
  for (std::size_t v = locations_.size(); v-- > 0;)
    for (std::size_t e = first_edge_[v]; e < first_edge_[v + 1]; ++e)
      if (exit_distance_[edge_heads_[e]] != unreachable)
        exit_distance_[v] = std::min(exit_distance_[v], exit_distance_[edge_heads_[e]] + 1);

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(edge_heads_.size());
  for (std::size_t e = 0; e < edge_heads_.size(); ++e)
    entries.emplace_back(static_cast<Eigen::Index>(edge_tails_[e]),
                         static_cast<Eigen::Index>(edge_heads_[e]), 0.0);
  const auto n = static_cast<Eigen::Index>(locations_.size());
  pattern_.resize(n, n);
  pattern_.setFromTriplets(entries.begin(), entries.end());
  pattern_.makeCompressed();
}

TransitionProbabilities uniform_transition_probabilities(const TransitionGraph& graph) {
  TransitionProbabilities p(graph.edge_count());
  for (std::size_t e = 0; e < p.size(); ++e)
    p[e] = 1.0 / static_cast<double>(graph.out_degree(graph.edge_tail(e)));
  return p;
}

TransitionProbabilities transition_probabilities_of(const TransitionGraph& graph, const Map& map) {
  TransitionProbabilities p(graph.edge_count());
  for (std::size_t e = 0; e < p.size(); ++e)
    p[e] = map.probability(graph.location(graph.edge_tail(e)), graph.location(graph.edge_head(e)));
  return p;
}

void store_transition_probabilities(const TransitionGraph& graph,
                                    std::span<const double> transition, Map& map) {
  for (std::size_t e = 0; e < graph.edge_count(); ++e)
    map.set_probability(graph.location(graph.edge_tail(e)), graph.location(graph.edge_head(e)),
                        transition[e]);
}

double constraint_violation(const TransitionGraph& graph, std::span<const double> transition,
                            double min_probability) {
  double worst = 0;
  for (std::size_t v = 0; v < graph.node_count(); ++v) {
    const std::size_t begin = graph.first_edge(v), end = begin + graph.out_degree(v);
    if (begin == end) continue;
    double sum = 0;
    for (std::size_t e = begin; e < end; ++e) {
      sum += transition[e];
      worst = std::max(worst, min_probability - transition[e]);
    }
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  return worst;
}

double largest_feasible_min_probability(const TransitionGraph& graph) {
  std::size_t degree = 1;
  for (std::size_t v = 0; v < graph.node_count(); ++v)
    degree = std::max(degree, graph.out_degree(v));
  return 1.0 / static_cast<double>(degree);
}

std::vector<double> visiting_probabilities(const TransitionGraph& graph,
                                           std::span<const double> transition) {
  return solve_visiting(graph, identity_minus_transitions(graph, transition));
}

std::vector<double> visiting_probabilities_by_cell(const TransitionGraph& graph,
                                                   std::span<const double> visiting) {
  std::vector<double> by_cell(graph.cell_count(), 0.0);
  for (std::size_t v = 0; v < graph.node_count(); ++v) by_cell[graph.location(v)] = visiting[v];
  return by_cell;
}

std::vector<double> unit_demand(const TransitionGraph& graph) {
  return std::vector<double>(graph.node_count(), 1.0);
}

std::vector<double> remaining_brick_demand(const TransitionGraph& graph, const Structure& structure,
                                           std::span<const Height> current_heights) {
  std::vector<double> demand(graph.node_count());
  for (std::size_t v = 0; v < demand.size(); ++v) {
    const Index cell = graph.location(v);
    const Height target = structure.height(cell);
    const Height built = current_heights.empty() ? 0 : current_heights[cell];
    demand[v] = built >= target ? 0.0 : static_cast<double>(target - built);
  }
  return demand;
}

VisitingObjective::VisitingObjective(const TransitionGraph& graph, std::vector<double> demand)
    : graph_(graph), demand_(std::move(demand)) {
  if (demand_.size() != graph.node_count())
    throw std::invalid_argument(
        fmt::format("expected a demand for each of the {} locations, got {}", graph.node_count(),
                    demand_.size()));
  level_of_node_.assign(graph.node_count(), TransitionGraph::unreachable);
  for (std::size_t v = 0; v < graph.node_count(); ++v) {
    const std::uint32_t distance = graph.exit_distance()[v];
    if (distance == TransitionGraph::unreachable || !(demand_[v] > 0)) continue;
    level_of_node_[v] = distance;
    if (level_size_.size() <= distance) level_size_.resize(distance + std::size_t{1}, 0);
    ++level_size_[distance];
  }
}

double VisitingObjective::of_visits(std::span<const double> visiting,
                                    std::span<double> d_visiting) const {
  std::vector<double> level_mean(level_size_.size(), 0.0);
  for (std::size_t v = 0; v < visiting.size(); ++v)
    if (level_of_node_[v] != TransitionGraph::unreachable)
      level_mean[level_of_node_[v]] += visiting[v] / demand_[v];
  for (std::size_t k = 0; k < level_mean.size(); ++k)
    if (level_size_[k] > 0) level_mean[k] /= static_cast<double>(level_size_[k]);
  double value = 0;
  for (std::size_t v = 0; v < visiting.size(); ++v) {
    double derivative = 0;
    if (level_of_node_[v] != TransitionGraph::unreachable) {
      const double deviation = visiting[v] / demand_[v] - level_mean[level_of_node_[v]];
      value += deviation * deviation;
      // The level mean's own derivative cancels: the deviations of a level sum to zero.
      derivative = 2.0 * deviation / demand_[v];
    }
    if (!d_visiting.empty()) d_visiting[v] = derivative;
  }
  return value;
}

double VisitingObjective::value(std::span<const double> transition) const {
  return of_visits(visiting_probabilities(graph_, transition));
}

double VisitingObjective::value_and_gradient(std::span<const double> transition,
                                             std::span<double> gradient,
                                             std::span<double> visiting_out) const {
  const SparseRowMatrix m = identity_minus_transitions(graph_, transition);
  const std::vector<double> visiting = solve_visiting(graph_, m);
  Eigen::VectorXd adjoint(static_cast<Eigen::Index>(graph_.node_count()));
  const double value = of_visits(visiting, {adjoint.data(), graph_.node_count()});
  // (I - T) lambda = dJ/dP: upper unit triangular (backward substitution, reverse topological).
  m.triangularView<Eigen::UnitUpper>().solveInPlace(adjoint);
  for (std::size_t e = 0; e < graph_.edge_count(); ++e)
    gradient[e] =
        visiting[graph_.edge_tail(e)] * adjoint[static_cast<Eigen::Index>(graph_.edge_head(e))];
  if (!visiting_out.empty()) std::copy(visiting.begin(), visiting.end(), visiting_out.begin());
  return value;
}

}  // namespace termes
