// Pearce & Kelly (2006) dynamic topological order on the grid; see the header.
#include "termes/compilers/csp_models/dynamic_topological_order.hpp"

#include <algorithm>
#include <stdexcept>

namespace termes {

DynamicTopologicalOrder::DynamicTopologicalOrder(const Structure& structure,
                                                 std::span<const Index> initial_order)
    : structure_(structure),
      position_(structure.cell_count(), 0),
      at_position_(initial_order.begin(), initial_order.end()),
      out_(structure.cell_count(), 0),
      in_(structure.cell_count(), 0),
      visit_mark_(structure.cell_count(), 0) {
  if (initial_order.size() != structure.location_count())
    throw std::invalid_argument(
        "dynamic topological order: the initial order must list every "
        "location once");
  for (std::uint32_t p = 0; p < at_position_.size(); ++p) position_[at_position_[p]] = p;
}

bool DynamicTopologicalOrder::mark(Index v) {
  if (visit_mark_[v] == epoch_) return false;
  visit_mark_[v] = epoch_;
  ++visited_vertices_;
  return true;
}

// Depth-first search from `first` over the affected region (Pearce & Kelly's dfs_f and dfs_b).
// Forward: along out-edges, positions below `bound`; returns false as soon as it reaches
// `target`, the tail of the new edge (the edge would close a cycle). Backward: along in-edges,
// positions above `bound` (target: no_index). The visited vertices go to `visited`.
bool DynamicTopologicalOrder::collect_region(Index first, bool forward, std::uint32_t bound,
                                             Index target, std::vector<Index>& visited) {
  const std::vector<DirectionMask>& edges = forward ? out_ : in_;
  stack_.assign(1, first);
  mark(first);
  while (!stack_.empty()) {
    const Index v = stack_.back();
    stack_.pop_back();
    visited.push_back(v);
    for (const Direction d : all_directions) {
      if (!(edges[v] & direction_bit(d))) continue;
      const Index w = structure_.neighbour(v, d);
      if (w == target) return false;
      const bool inside = forward ? position_[w] < bound : position_[w] > bound;
      if (inside && mark(w)) stack_.push_back(w);
    }
  }
  return true;
}

// The affected vertices take the positions they occupied, in the order: first the vertices
// reaching the tail (backward_), then those reachable from the head (forward_), each group in
// its old relative order. Every other vertex keeps its position.
void DynamicTopologicalOrder::renumber_affected() {
  const auto by_position = [&](Index a, Index b) { return position_[a] < position_[b]; };
  std::sort(backward_.begin(), backward_.end(), by_position);
  std::sort(forward_.begin(), forward_.end(), by_position);
  freed_positions_.clear();
  for (const Index v : backward_) freed_positions_.push_back(position_[v]);
  for (const Index v : forward_) freed_positions_.push_back(position_[v]);
  std::sort(freed_positions_.begin(), freed_positions_.end());
  std::size_t next = 0;
  for (const std::vector<Index>* group : {&backward_, &forward_})
    for (const Index v : *group) {
      position_[v] = freed_positions_[next++];
      at_position_[position_[v]] = v;
    }
}

bool DynamicTopologicalOrder::add_edge(Index from, Index to) {
  const std::uint32_t lower = position_[to], upper = position_[from];
  if (lower < upper) {
    ++reorderings_;
    if (++epoch_ == 0) {  // the marks wrapped around: start afresh
      std::fill(visit_mark_.begin(), visit_mark_.end(), 0);
      epoch_ = 1;
    }
    forward_.clear();
    backward_.clear();
    if (!collect_region(to, true, upper, from, forward_)) return false;
    collect_region(from, false, lower, no_index, backward_);
    renumber_affected();
  }
  const Direction d = direction_between(structure_, from, to);
  out_[from] |= direction_bit(d);
  in_[to] |= direction_bit(opposite(d));
  return true;
}

void DynamicTopologicalOrder::remove_edge(Index from, Index to) {
  const Direction d = direction_between(structure_, from, to);
  out_[from] &= static_cast<DirectionMask>(~direction_bit(d));
  in_[to] &= static_cast<DirectionMask>(~direction_bit(opposite(d)));
}

}  // namespace termes
