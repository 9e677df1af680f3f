// Transition and visiting probabilities of a map (Sec. 8 of Deng, Hua, Napp, Petersen).
//
// A robot walks from the start to an exit, at each location taking one outgoing traversable map
// edge with that edge's transition probability p_ji. Because a valid map is acyclic, a robot visits
// each location at most once per trip, and the probability that it visits location i is
//     P_start = 1,    P_i = sum over parents j of P_j * p_ji,
// i.e. P solves (I - T)^T P = e_start, where T is the (strictly triangular, in topological order)
// matrix of transition probabilities. Locations that are rarely visited get their bricks late, so
// Sec. 8 chooses p to equalise P_i among the locations at the same map distance to the exits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// Throws std::invalid_argument unless the structure is well formed (structure_problem) and the
// map has its grid size: what every Sec. 8 computation needs.
void require_structure_and_map(const Structure& structure, const Map& map);

// The part of a map robots walk on (Sec. 8): directed map edges between locations whose target
// heights differ by at most one. Nodes are the locations, numbered in a topological order of
// these edges with the start as early as possible (node numbers are not cell indices; see
// location() and node_of()). Edges are numbered by tail node, and within one tail by head node,
// so the outgoing edges of a node are a contiguous range: one probability simplex of the
// optimisation (Sec. 8: "each location's outgoing probabilities sum to 1").
class TransitionGraph {
 public:
  static constexpr std::size_t no_node = std::numeric_limits<std::size_t>::max();
  static constexpr std::uint32_t unreachable = std::numeric_limits<std::uint32_t>::max();

  // Throws std::invalid_argument if the structure is not well formed, the map has another grid
  // size, or the traversable map edges contain a directed cycle (naming a location on it).
  // Non-traversable and undirected edges are ignored; the map need not be fully valid.
  TransitionGraph(const Structure& structure, const Map& map);

  std::size_t node_count() const { return locations_.size(); }
  std::size_t cell_count() const { return node_of_cell_.size(); }
  std::size_t edge_count() const { return edge_heads_.size(); }
  std::size_t start_node() const { return start_node_; }
  const std::vector<std::size_t>& exit_nodes() const { return exit_nodes_; }

  Index location(std::size_t node) const { return locations_[node]; }
  // The node of a cell, or no_node if the cell is not a location.
  std::size_t node_of(Index cell) const { return node_of_cell_[cell]; }

  // Outgoing edges of `node`: [first_edge(node), first_edge(node + 1)).
  std::size_t first_edge(std::size_t node) const { return first_edge_[node]; }
  std::size_t out_degree(std::size_t node) const {
    return first_edge_[node + 1] - first_edge_[node];
  }
  std::size_t edge_tail(std::size_t edge) const { return edge_tails_[edge]; }
  std::size_t edge_head(std::size_t edge) const { return edge_heads_[edge]; }

  // Fewest traversable edges from each node to an exit ("map distance to the exits", Sec. 8);
  // `unreachable` for nodes that reach no exit (impossible in a valid map, Property 3).
  const std::vector<std::uint32_t>& exit_distance() const { return exit_distance_; }

  // The sparsity pattern of I - T (row = tail, column = head, strictly upper triangular): one
  // stored entry per edge, in edge order, so valuePtr()[e] belongs to edge e.
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& pattern() const { return pattern_; }

 private:
  std::vector<Index> locations_;
  std::vector<std::size_t> node_of_cell_;
  std::vector<std::size_t> first_edge_;
  std::vector<std::size_t> edge_tails_;
  std::vector<std::size_t> edge_heads_;
  std::vector<std::size_t> exit_nodes_;
  std::vector<std::uint32_t> exit_distance_;
  std::size_t start_node_ = no_node;
  Eigen::SparseMatrix<double, Eigen::RowMajor> pattern_;
};

// Transition probabilities, one per edge of a TransitionGraph, in edge order.
using TransitionProbabilities = std::vector<double>;

// The baseline of Sec. 8: every outgoing traversable edge of a location equally likely.
TransitionProbabilities uniform_transition_probabilities(const TransitionGraph& graph);

// The probabilities stored in a map (0 for edges without one). The map is the one the graph was
// built from.
TransitionProbabilities transition_probabilities_of(const TransitionGraph& graph, const Map& map);

// Stores p in the map (which the graph was built from), one value per traversable edge.
void store_transition_probabilities(const TransitionGraph& graph,
                                    std::span<const double> transition, Map& map);

// The largest amount by which p violates the constraints of Sec. 8: p_e >= min_probability for
// every edge and, for every node with outgoing edges, the sum of its outgoing p_e equals 1.
// 0 for feasible p.
double constraint_violation(const TransitionGraph& graph, std::span<const double> transition,
                            double min_probability);

// The largest min_probability for which feasible p exist: 1 / (largest out-degree); 1 if there
// are no edges.
double largest_feasible_min_probability(const TransitionGraph& graph);

// Visiting probabilities P (one per node, in node order) for transition probabilities p:
// P_start = 1 and P_i = sum_j P_j p_ji, by a sparse unit-triangular solve of (I - T)^T P = e_start
// (Eigen). Nodes the start does not reach get 0.
std::vector<double> visiting_probabilities(const TransitionGraph& graph,
                                           std::span<const double> transition);

// The same P, one value per grid cell (0 for cells that are not locations), for pictures.
std::vector<double> visiting_probabilities_by_cell(const TransitionGraph& graph,
                                                   std::span<const double> visiting);

// What the objective equalises per location: P_i / demand_i. Demand 1 everywhere is the paper's
// objective; demand = bricks still needed is its proposed extension (Sec. 8, future work): a
// location that needs twice the bricks should be visited twice as often. Locations of demand 0
// (finished) are left out.
std::vector<double> unit_demand(const TransitionGraph& graph);
// Bricks still needed per node: target height minus `current_heights` (one per cell; empty means
// nothing built yet, so the demand is the target height).
std::vector<double> remaining_brick_demand(const TransitionGraph& graph, const Structure& structure,
                                           std::span<const Height> current_heights = {});

// The objective of Sec. 8 as a function of the transition probabilities p:
//     J(p) = sum over levels L  sum over i in L  (q_i - mean_{k in L} q_k)^2,   q_i = P_i / d_i,
// where a level is the set of locations at the same map distance to the exits and d is the demand.
// Its gradient is exact: the adjoint of the visiting-probability system through the DAG,
//     dJ/dp_ji = P_j * lambda_i   with   (I - T) lambda = dJ/dP,
// one sparse triangular solve forwards and one backwards (O(edges) each).
class VisitingObjective {
 public:
  // `demand` has one entry per node (see unit_demand, remaining_brick_demand).
  VisitingObjective(const TransitionGraph& graph, std::vector<double> demand);

  const TransitionGraph& graph() const { return graph_; }
  const std::vector<double>& demand() const { return demand_; }
  // Level of each node (0 = the exits), or `TransitionGraph::unreachable`.
  std::uint32_t level(std::size_t node) const { return graph_.exit_distance()[node]; }

  // J for given visiting probabilities P; if `d_visiting` is not empty it receives dJ/dP.
  double of_visits(std::span<const double> visiting, std::span<double> d_visiting = {}) const;
  // J(p).
  double value(std::span<const double> transition) const;
  // J(p); `gradient` (one entry per edge) receives dJ/dp, and `visiting` (one per node), if not
  // empty, the visiting probabilities P computed on the way.
  double value_and_gradient(std::span<const double> transition, std::span<double> gradient,
                            std::span<double> visiting = {}) const;

 private:
  const TransitionGraph& graph_;
  std::vector<double> demand_;
  std::vector<std::uint32_t> level_of_node_;  // dense level number, or unreachable if left out
  std::vector<std::size_t> level_size_;
};

}  // namespace termes
