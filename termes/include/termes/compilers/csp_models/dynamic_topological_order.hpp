// Incremental cycle detection on the grid for the CSP compilers' "no cycle" propagator
// (Property 1; Sec. 4 and 5). A directed graph on the locations of a structure, whose edges join
// 4-adjacent locations, kept acyclic together with a topological order of its vertices by the
// dynamic topological sort of Pearce & Kelly ("A dynamic topological sort algorithm for directed
// acyclic graphs", ACM JEA 11, 2006):
//  * adding u -> v when u already comes before v in the order costs O(1);
//  * otherwise only the "affected region" between the two positions is searched: the vertices
//    reachable from v that come before u (if u is among them the edge closes a cycle) and those
//    reaching u that come after v; then just these vertices are re-numbered;
//  * removing an edge keeps the order topological, so it costs O(1). This is what makes the
//    structure fit a backtracking search: undoing an edge never needs any re-ordering.
// Starting from an order in which edges pointing away from the start are forward (breadth-first
// distance), the paper's value ordering makes almost every insertion the O(1) case.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "termes/model/grid.hpp"
#include "termes/model/structure.hpp"

namespace termes {

class DynamicTopologicalOrder {
 public:
  // `initial_order` lists every location of `structure` once; it is the starting topological
  // order (the graph starts without edges). The structure must outlive this object.
  DynamicTopologicalOrder(const Structure& structure, std::span<const Index> initial_order);

  bool has_edge(Index from, Index to) const {
    return (out_[from] & direction_bit(direction_between(structure_, from, to))) != 0;
  }
  // Adds from -> to between adjacent locations (precondition: not present yet). Returns false and
  // changes nothing if the edge would close a directed cycle (the reverse edge counts: a 2-cycle).
  bool add_edge(Index from, Index to);
  // Removes the edge from -> to (precondition: present). The order stays topological.
  void remove_edge(Index from, Index to);

  // Position of a location in the current topological order: every edge goes from a smaller to
  // a larger position.
  std::uint32_t position(Index location) const { return position_[location]; }
  DirectionMask outgoing(Index location) const { return out_[location]; }
  DirectionMask incoming(Index location) const { return in_[location]; }

  // Work done: insertions that needed a search, and vertices visited by those searches.
  std::uint64_t reorderings() const { return reorderings_; }
  std::uint64_t visited_vertices() const { return visited_vertices_; }

 private:
  bool collect_region(Index first, bool forward, std::uint32_t bound, Index target,
                      std::vector<Index>& visited);
  void renumber_affected();
  bool mark(Index v);

  const Structure& structure_;
  std::vector<std::uint32_t> position_;    // per cell
  std::vector<Index> at_position_;         // per position
  std::vector<DirectionMask> out_, in_;    // per cell
  std::vector<std::uint32_t> visit_mark_;  // per cell: == epoch_ when visited by this search
  std::uint32_t epoch_ = 0;
  std::vector<Index> stack_, forward_, backward_;
  std::vector<std::uint32_t> freed_positions_;
  std::uint64_t reorderings_ = 0;
  std::uint64_t visited_vertices_ = 0;
};

}  // namespace termes
