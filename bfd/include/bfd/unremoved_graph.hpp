// The traversable graph of the unremoved locations ("the unvisited structure" of Sec. 6) as an
// implicit Boost.Graph: nothing is stored, out-edges are computed from the grid. Used with
// boost::breadth_first_visit by bfd0 (a count) and bfd (a spanning tree), and by the
// connectivity check before disassembly.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>

#include "bfd/disassembly.hpp"
#include "termes/model/structure.hpp"

namespace termes::bfd {

// Vertices: cell indices of unremoved locations. Edges: 4-adjacent unremoved locations whose
// heights differ by at most one. `excluded` (if not no_index) is treated as removed as well, to
// ask "what if it were removed?" without touching the state.
struct UnremovedTraversableGraph {
  const DisassemblyState* state = nullptr;
  Index excluded = no_index;

  UnremovedTraversableGraph() = default;
  explicit UnremovedTraversableGraph(const DisassemblyState& s, Index excluded_location = no_index)
      : state(&s), excluded(excluded_location) {}

  // The traversable unremoved neighbours of v by Direction (no_index where there is none).
  std::array<Index, 4> steps(Index v) const {
    const Structure& structure = state->structure();
    std::array<Index, 4> out = state->neighbours(v);
    for (Index& n : out)
      if (n != no_index &&
          (state->is_removed(n) || n == excluded || !structure.traversable(v, n)))
        n = no_index;
    return out;
  }
};

struct GridEdge {
  Index source = no_index;
  Index target = no_index;
  friend bool operator==(const GridEdge&, const GridEdge&) = default;
};

// The out-edges of one vertex: its steps in the order north, east, south, west.
class UnremovedOutEdgeIterator
    : public boost::iterator_facade<UnremovedOutEdgeIterator, GridEdge,
                                    boost::forward_traversal_tag, GridEdge> {
 public:
  UnremovedOutEdgeIterator() = default;
  // The first out-edge of v.
  UnremovedOutEdgeIterator(const UnremovedTraversableGraph& graph, Index v)
      : v_(v), targets_(graph.steps(v)), direction_(0) {
    skip_absent();
  }
  // Past the last out-edge of v.
  explicit UnremovedOutEdgeIterator(Index v) : v_(v) {}

 private:
  friend class boost::iterator_core_access;
  GridEdge dereference() const { return {v_, targets_[direction_]}; }
  bool equal(const UnremovedOutEdgeIterator& other) const {
    return v_ == other.v_ && direction_ == other.direction_;
  }
  void increment() {
    ++direction_;
    skip_absent();
  }
  void skip_absent() {
    while (direction_ < 4 && targets_[direction_] == no_index) ++direction_;
  }

  Index v_ = no_index;
  std::array<Index, 4> targets_{no_index, no_index, no_index, no_index};
  unsigned direction_ = 4;
};

inline std::pair<UnremovedOutEdgeIterator, UnremovedOutEdgeIterator> out_edges(
    Index v, const UnremovedTraversableGraph& g) {
  return {UnremovedOutEdgeIterator(g, v), UnremovedOutEdgeIterator(v)};
}
inline std::size_t out_degree(Index v, const UnremovedTraversableGraph& g) {
  std::size_t degree = 0;
  for (const Index n : g.steps(v)) degree += n != no_index;
  return degree;
}
inline Index source(const GridEdge& e, const UnremovedTraversableGraph&) { return e.source; }
inline Index target(const GridEdge& e, const UnremovedTraversableGraph&) { return e.target; }

}  // namespace termes::bfd

namespace boost {
template <>
struct graph_traits<termes::bfd::UnremovedTraversableGraph> {
  using vertex_descriptor = termes::Index;
  using edge_descriptor = termes::bfd::GridEdge;
  using directed_category = undirected_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using traversal_category = incidence_graph_tag;
  using out_edge_iterator = termes::bfd::UnremovedOutEdgeIterator;
  using degree_size_type = std::size_t;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return termes::no_index; }
};
}  // namespace boost

namespace termes::bfd {

// A Boost.Graph colour map with one byte per cell (boost::two_bit_color_map costs shifts and
// masks on every access; boost::default_color_type is four bytes).
class ByteColorMap {
 public:
  using key_type = Index;
  using value_type = boost::default_color_type;
  using reference = value_type;
  using category = boost::read_write_property_map_tag;

  explicit ByteColorMap(std::uint8_t* colors) : colors_(colors) {}
  friend value_type get(const ByteColorMap& map, Index v) {
    return static_cast<value_type>(map.colors_[v]);
  }
  friend void put(const ByteColorMap& map, Index v, value_type color) {
    map.colors_[v] = static_cast<std::uint8_t>(color);
  }

 private:
  std::uint8_t* colors_;
};

// Breadth-first search from one vertex with boost::breadth_first_visit, reusable without
// clearing all cells: the queue keeps every discovered vertex, and only those are reset to white
// afterwards, so a search costs the size of what it reaches, not of the grid.
class BreadthFirstSearcher {
 public:
  explicit BreadthFirstSearcher(std::size_t cell_count)
      : colors_(cell_count, static_cast<std::uint8_t>(boost::white_color)) {}

  // Visits everything reachable from `source` in g; calls on_tree_edge(parent, child) for every
  // vertex discovered after the source. Returns the number of vertices reached (with the source).
  template <typename TreeEdgeCallback>
  std::size_t search(const UnremovedTraversableGraph& g, Index source,
                     TreeEdgeCallback&& on_tree_edge) {
    using Callback = std::remove_reference_t<TreeEdgeCallback>;
    queue_.clear();
    const ByteColorMap colors(colors_.data());
    breadth_first_visit(g, source, queue_, TreeEdgeVisitor<Callback>{{}, &on_tree_edge}, colors);
    for (const Index v : queue_.discovered()) colors_[v] = boost::white_color;
    return queue_.discovered().size();
  }
  std::size_t search(const UnremovedTraversableGraph& g, Index source) {
    return search(g, source, [](Index, Index) {});
  }
  // The vertices reached by the last search, in breadth-first order.
  std::span<const Index> discovered() const { return queue_.discovered(); }

 private:
  // A Boost.Graph Buffer that pops by advancing a cursor, so it ends up holding all discovered
  // vertices in order.
  class RecordingQueue {
   public:
    using value_type = Index;
    void push(Index v) { items_.push_back(v); }
    void pop() { ++head_; }
    Index& top() { return items_[head_]; }
    const Index& top() const { return items_[head_]; }
    bool empty() const { return head_ == items_.size(); }
    std::size_t size() const { return items_.size() - head_; }
    void clear() { items_.clear(), head_ = 0; }
    std::span<const Index> discovered() const { return items_; }

   private:
    std::vector<Index> items_;
    std::size_t head_ = 0;
  };

  template <typename Callback>
  struct TreeEdgeVisitor : boost::default_bfs_visitor {
    Callback* callback;
    template <typename Graph>
    void tree_edge(const GridEdge& e, const Graph&) const {
      (*callback)(e.source, e.target);
    }
  };

  std::vector<std::uint8_t> colors_;  // boost::default_color_type values; white between searches
  RecordingQueue queue_;
};

}  // namespace termes::bfd
