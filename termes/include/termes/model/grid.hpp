// The grid layer: directions and their masks, the neighbourhood of a location, and the location
// graph (Sec. 2: locations joined by 4-adjacency) as an implicit Boost.Graph with vertex and edge
// filters, with the searches every part of the toolkit runs on it: reachability, breadth-first
// distances, and a topological order or a directed cycle (Property 1).
#pragma once

#include <array>
#include <bit>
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

#include "termes/model/structure.hpp"

namespace termes {

// ---- Directions ----

// A set of directions as bits (1 << Direction).
using DirectionMask = std::uint8_t;
constexpr DirectionMask direction_bit(Direction d) {
  return static_cast<DirectionMask>(1u << static_cast<unsigned>(d));
}
// The direction a quarter turn clockwise from d (one of the two perpendicular to d).
constexpr Direction clockwise(Direction d) {
  return static_cast<Direction>((static_cast<unsigned>(d) + 1) & 3u);
}
// Calls f(d) for every direction d in the mask, in the order north, east, south, west.
template <typename F>
constexpr void for_each_direction(DirectionMask mask, F&& f) {
  for (unsigned bits = mask; bits != 0; bits &= bits - 1)
    f(static_cast<Direction>(std::countr_zero(bits)));
}

// The direction in which `to` lies from its 4-adjacent cell `from` (precondition: adjacent).
inline Direction direction_between(const Structure& structure, Index from, Index to) {
  // Rows first: in a one-column grid the south neighbour is also at index + 1.
  const Index cols = structure.cols();
  if (to == from + cols) return Direction::south;
  if (from == to + cols) return Direction::north;
  return to > from ? Direction::east : Direction::west;
}

// The cell next to v in direction d (precondition: it is in the grid).
constexpr Index step(std::uint32_t cols, Index v, Direction d) {
  switch (d) {
    case Direction::north:
      return v - cols;
    case Direction::east:
      return v + 1;
    case Direction::south:
      return v + cols;
    case Direction::west:
      return v - 1;
  }
  return no_index;
}

// ---- Neighbours ----

// The neighbouring locations of a cell by Direction (no_index where there is none), as
// Structure::neighbour gives them, without a division per call: v / cols is one multiplication
// by magic = floor((2^64 - 1) / cols) + 1, exact for every 32-bit v (Lemire, Kaser, Kurz 2019,
// "Faster remainder by direct computation"). The removal searches of Sec. 6 ask this millions
// of times.
class GridNeighbours {
 public:
  explicit GridNeighbours(const Structure& structure)
      : structure_(&structure),
        rows_(structure.rows()),
        cols_(structure.cols()),
        magic_(cols_ > 1 ? ~std::uint64_t{0} / cols_ + 1 : 0) {}

  const Structure& structure() const { return *structure_; }
  std::uint32_t cols() const { return cols_; }
  std::uint32_t row(Index v) const {
    __extension__ using Wide = unsigned __int128;
    return cols_ > 1 ? static_cast<std::uint32_t>((static_cast<Wide>(magic_) * v) >> 64) : v;
  }
  std::uint32_t col(Index v, std::uint32_t row_of_v) const { return v - row_of_v * cols_; }

  std::array<Index, 4> operator()(Index v) const {
    const std::uint32_t r = row(v), c = col(v, r);
    std::array<Index, 4> n{r > 0 ? v - cols_ : no_index, c + 1 < cols_ ? v + 1 : no_index,
                           r + 1 < rows_ ? v + cols_ : no_index, c > 0 ? v - 1 : no_index};
    for (Index& i : n)
      if (i != no_index && !structure_->is_location(i)) i = no_index;
    return n;
  }

 private:
  const Structure* structure_;
  std::uint32_t rows_, cols_;
  std::uint64_t magic_;
};

// What the local conditions of a location depend on (Properties 2 and 5, the sink/source
// condition): which neighbours exist, which steps are traversable, and its role.
struct Neighbourhood {
  Index location = no_index;
  std::array<Index, 4> neighbours{no_index, no_index, no_index, no_index};  // by Direction
  DirectionMask present = 0;      // directions in which a neighbouring location exists
  DirectionMask traversable = 0;  // those whose step is traversable (heights differ by <= 1)
  bool is_start = false;
  bool is_exit = false;
};
// Inline: breadth-first disassembly gathers one for every candidate it tries, in its hot loop.
inline Neighbourhood neighbourhood(const GridNeighbours& grid, Index location) {
  const Structure& structure = grid.structure();
  Neighbourhood result{location, grid(location)};
  result.is_start = structure.is_start(location);
  result.is_exit = structure.is_exit(location);
  for (const Direction d : all_directions) {
    const Index n = result.neighbours[static_cast<unsigned>(d)];
    if (n == no_index) continue;
    result.present |= direction_bit(d);
    if (structure.traversable(location, n)) result.traversable |= direction_bit(d);
  }
  return result;
}
inline Neighbourhood neighbourhood(const Structure& structure, Index location) {
  return neighbourhood(GridNeighbours(structure), location);
}

// ---- The location graph as an implicit Boost.Graph ----

// Vertex filters: which locations are vertices. Edge filters: which steps between neighbouring
// vertices are edges, as a predicate keep(from, direction, to) ...
struct AnyLocation {
  bool operator()(Index) const { return true; }
};
struct AnyStep {
  bool operator()(Index, Direction, Index) const { return true; }
};
// Robots can make the step (Sec. 2: heights differ by at most one).
struct TraversableStep {
  const Structure* structure;
  bool operator()(Index from, Direction, Index to) const {
    return structure->traversable(from, to);
  }
};
// ... or, where they are at hand, as masks: out(v) the directions of the edges leaving v, in(v)
// those of the edges entering it (which must mirror out, and name neighbouring locations only).
// This is the validator's form: one byte per cell and step, no neighbour look-up.
template <typename Out, typename In>
struct EdgesByMask {
  Out out;
  In in;
};
template <typename Out, typename In>
EdgesByMask(Out, In) -> EdgesByMask<Out, In>;

template <typename T>
inline constexpr bool is_edges_by_mask = false;
template <typename Out, typename In>
inline constexpr bool is_edges_by_mask<EdgesByMask<Out, In>> = true;

struct GridEdge {
  Index source = no_index;
  Index target = no_index;
  friend bool operator==(const GridEdge&, const GridEdge&) = default;
};

// Vertices: the cells that are locations and pass the vertex filter. Edges: the steps to
// neighbouring vertices that pass the edge filter, directed (a filter may admit one direction of
// a pair only). Nothing is stored: out-edges are computed from the grid, in the order north,
// east, south, west. A search starts at a vertex; it only ever steps to vertices.
template <typename VertexFilter = AnyLocation, typename EdgeFilter = AnyStep>
class LocationGraph {
 public:
  explicit LocationGraph(const Structure& structure, VertexFilter keep_vertex = {},
                         EdgeFilter keep_edge = {})
      : grid_(structure), keep_vertex_(std::move(keep_vertex)), keep_edge_(std::move(keep_edge)) {}

  const Structure& structure() const { return grid_.structure(); }
  std::size_t cell_count() const { return structure().cell_count(); }
  bool has_vertex(Index v) const { return structure().is_location(v) && keep_vertex_(v); }
  Index step(Index v, Direction d) const { return termes::step(grid_.cols(), v, d); }

  // The directions of the edges leaving / entering the vertex v.
  DirectionMask out_directions(Index v) const { return directions(v, false); }
  DirectionMask in_directions(Index v) const { return directions(v, true); }
  // The heads of the edges leaving v by Direction, no_index where there is none: what an
  // out-edge iterator walks.
  std::array<Index, 4> out_neighbours(Index v) const {
    if constexpr (is_edges_by_mask<EdgeFilter>) {
      std::array<Index, 4> n{no_index, no_index, no_index, no_index};
      for_each_direction(out_directions(v),
                         [&](Direction d) { n[static_cast<unsigned>(d)] = step(v, d); });
      return n;
    } else {
      std::array<Index, 4> n = grid_(v);
      for (const Direction d : all_directions) {
        Index& w = n[static_cast<unsigned>(d)];
        if (w != no_index && !joined(v, d, w, false)) w = no_index;
      }
      return n;
    }
  }
  // Calls f(w) for every edge v -> w for which wanted(w) holds, asking wanted(w) before the
  // filters: a search that has already reached w then pays nothing for the edge (no height
  // look-up for TraversableStep).
  template <typename Wanted, typename F>
  void for_each_wanted_out_neighbour(Index v, Wanted&& wanted, F&& f) const {
    if constexpr (is_edges_by_mask<EdgeFilter>) {
      for_each_direction(
          out_directions(v),
          [&](Direction d) {
            if (const Index w = step(v, d); wanted(w)) f(w);
          });
    } else {
      const std::array<Index, 4> n = grid_(v);
      for (const Direction d : all_directions) {
        const Index w = n[static_cast<unsigned>(d)];
        if (w != no_index && wanted(w) && joined(v, d, w, false)) f(w);
      }
    }
  }

 private:
  // The filters' one test: whether the vertex v and its neighbour w (a location, in direction
  // d) are joined by an edge v -> w, or w -> v if `incoming`.
  bool joined(Index v, Direction d, Index w, bool incoming) const {
    return keep_vertex_(w) && (incoming ? keep_edge_(w, opposite(d), v) : keep_edge_(v, d, w));
  }
  DirectionMask directions(Index v, bool incoming) const {
    if constexpr (is_edges_by_mask<EdgeFilter>) {
      return keep_vertices(v, incoming ? keep_edge_.in(v) : keep_edge_.out(v));
    } else {
      const std::array<Index, 4> n = grid_(v);
      DirectionMask result = 0;
      for (const Direction d : all_directions) {
        const Index w = n[static_cast<unsigned>(d)];
        if (w != no_index && joined(v, d, w, incoming)) result |= direction_bit(d);
      }
      return result;
    }
  }
  // The directions of `mask` (from v) whose neighbour passes the vertex filter.
  DirectionMask keep_vertices(Index v, DirectionMask mask) const {
    if constexpr (!std::is_same_v<VertexFilter, AnyLocation>)
      for_each_direction(mask, [&](Direction d) {
        if (!keep_vertex_(step(v, d))) mask &= static_cast<DirectionMask>(~direction_bit(d));
      });
    return mask;
  }

  GridNeighbours grid_;
  VertexFilter keep_vertex_;
  EdgeFilter keep_edge_;
};

// The steps robots can make between locations (Sec. 2), both ways.
inline LocationGraph<AnyLocation, TraversableStep> traversable_graph(const Structure& structure) {
  return LocationGraph<AnyLocation, TraversableStep>(structure, {}, {&structure});
}

// The out-edges of one vertex. It holds the heads themselves, gathered once, rather than a
// direction mask and the graph: Boost.Graph's searches dereference every edge, and a step
// from a direction there made bfd's spanning-tree searches 1.15-1.5 times slower
// (docs/results.md, "The redesign of the house").
template <typename Graph>
class LocationOutEdgeIterator
    : public boost::iterator_facade<LocationOutEdgeIterator<Graph>, GridEdge,
                                    boost::forward_traversal_tag, GridEdge> {
 public:
  LocationOutEdgeIterator() = default;
  // The first out-edge of v.
  LocationOutEdgeIterator(const Graph& graph, Index v)
      : v_(v), heads_(graph.out_neighbours(v)), direction_(0) {
    skip_absent();
  }
  // Past the last out-edge of v.
  explicit LocationOutEdgeIterator(Index v) : v_(v) {}

 private:
  friend class boost::iterator_core_access;
  GridEdge dereference() const { return {v_, heads_[direction_]}; }
  bool equal(const LocationOutEdgeIterator& other) const {
    return v_ == other.v_ && direction_ == other.direction_;
  }
  void increment() {
    ++direction_;
    skip_absent();
  }
  void skip_absent() {
    while (direction_ < 4 && heads_[direction_] == no_index) ++direction_;
  }

  Index v_ = no_index;
  std::array<Index, 4> heads_{no_index, no_index, no_index, no_index};
  unsigned direction_ = 4;
};

template <typename V, typename E>
std::pair<LocationOutEdgeIterator<LocationGraph<V, E>>,
          LocationOutEdgeIterator<LocationGraph<V, E>>>
out_edges(Index v, const LocationGraph<V, E>& g) {
  return {LocationOutEdgeIterator<LocationGraph<V, E>>(g, v),
          LocationOutEdgeIterator<LocationGraph<V, E>>(v)};
}
template <typename V, typename E>
std::size_t out_degree(Index v, const LocationGraph<V, E>& g) {
  return static_cast<std::size_t>(std::popcount(static_cast<unsigned>(g.out_directions(v))));
}
template <typename V, typename E>
Index source(const GridEdge& e, const LocationGraph<V, E>&) {
  return e.source;
}
template <typename V, typename E>
Index target(const GridEdge& e, const LocationGraph<V, E>&) {
  return e.target;
}

}  // namespace termes

namespace boost {
template <typename V, typename E>
struct graph_traits<termes::LocationGraph<V, E>> {
  using vertex_descriptor = termes::Index;
  using edge_descriptor = termes::GridEdge;
  using directed_category = directed_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using traversal_category = incidence_graph_tag;
  using out_edge_iterator = termes::LocationOutEdgeIterator<termes::LocationGraph<V, E>>;
  using degree_size_type = std::size_t;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return termes::no_index; }
};
}  // namespace boost

namespace termes {

// ---- Searches ----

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

// Breadth-first search with boost::breadth_first_visit, reusable without clearing all cells: the
// queue keeps every discovered vertex, and only those are reset to white afterwards, so a search
// costs the size of what it reaches, not of the grid.
class BreadthFirstSearcher {
 public:
  explicit BreadthFirstSearcher(std::size_t cell_count)
      : colors_(cell_count, static_cast<std::uint8_t>(boost::white_color)) {}

  // Visits everything reachable from the sources (vertices of g, each once) in g; calls
  // on_tree_edge(parent, child) for every vertex discovered after the sources. Returns the
  // number of vertices reached (with the sources).
  template <typename Graph, typename TreeEdgeCallback>
  std::size_t search(const Graph& g, std::span<const Index> sources,
                     TreeEdgeCallback&& on_tree_edge) {
    using Callback = std::remove_reference_t<TreeEdgeCallback>;
    queue_.clear();
    const ByteColorMap colors(colors_.data());
    breadth_first_visit(g, sources.begin(), sources.end(), queue_,
                        TreeEdgeVisitor<Callback>{{}, &on_tree_edge}, colors);
    for (const Index v : queue_.discovered()) colors_[v] = boost::white_color;
    return queue_.discovered().size();
  }
  template <typename Graph, typename TreeEdgeCallback>
  std::size_t search(const Graph& g, Index source, TreeEdgeCallback&& on_tree_edge) {
    return search(g, std::span<const Index>(&source, 1),
                  std::forward<TreeEdgeCallback>(on_tree_edge));
  }
  template <typename Graph>
  std::size_t search(const Graph& g, Index source) {
    return search(
        g, source, [](Index, Index) {});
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

inline constexpr std::uint32_t unreached_distance = ~std::uint32_t{0};

// Per cell, the number of edges on a shortest path from any of the sources (vertices of g, each
// once) in g; unreached_distance for cells not reached.
template <typename Graph>
std::vector<std::uint32_t> breadth_first_distances(const Graph& g, std::span<const Index> sources) {
  // Written out, with the distances as the only marks and asked before the edge filter: over
  // boost::breadth_first_visit, with a colour map of its own and every filter evaluated, the
  // distances that exact's greedy phases and the sat phases start from cost about twice as much.
  std::vector<std::uint32_t> distance(g.cell_count(), unreached_distance);
  std::vector<Index> queue(sources.begin(), sources.end());
  for (const Index v : sources) distance[v] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Index v = queue[head];
    const std::uint32_t next = distance[v] + 1;
    g.for_each_wanted_out_neighbour(
        v, [&](Index w) { return distance[w] == unreached_distance; },
        [&](Index w) {
          distance[w] = next;
          queue.push_back(w);
        });
  }
  return distance;
}
template <typename Graph>
std::vector<std::uint32_t> breadth_first_distances(const Graph& g, Index source) {
  return breadth_first_distances(g, std::span<const Index>(&source, 1));
}

// Per cell, 1 iff some source (a vertex of g) reaches it in g. The order of the search is left
// open, and it runs depth first: a breadth-first wave across a 4096-wide grid touches a new
// memory page at every step, while the stack stays among nearby cells. Hand-written over the
// view rather than with boost::breadth_first_visit: it is the validator's loop as it was before
// the grid layer (one flag byte per cell, no colour map, no visitor), and docs/results.md
// ("Grid layer") measures the validator with it. The mark is asked before the filters, as in
// breadth_first_distances: exact's certificates search with a vertex filter and TraversableStep.
template <typename Graph>
std::vector<std::uint8_t> reachable_from(const Graph& g, std::span<const Index> sources) {
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::vector<Index> stack;
  for (const Index v : sources)
    if (!seen[v]) seen[v] = 1, stack.push_back(v);
  while (!stack.empty()) {
    const Index u = stack.back();
    stack.pop_back();
    g.for_each_wanted_out_neighbour(
        u, [&](Index v) { return seen[v] == 0; },
        [&](Index v) {
          seen[v] = 1;
          stack.push_back(v);
        });
  }
  return seen;
}
template <typename Graph>
std::vector<std::uint8_t> reachable_from(const Graph& g, Index source) {
  return reachable_from(g, std::span<const Index>(&source, 1));
}

// In which order Kahn's algorithm takes the vertices that are ready (all predecessors ordered).
enum class ReadyOrder : std::uint8_t {
  // A queue: the sources first, in index order (with `first`, if it is a source, before them),
  // then the vertices in the order they become ready.
  first_in_first_out,
  // A stack: the last vertex to become ready next. Depth first stays among nearby cells (see
  // reachable_from), for callers that only need some topological order or the cycle.
  last_in_first_out,
};

struct TopologicalOrderOrCycle {
  // The vertices Kahn's algorithm could order, in that order: all of them iff there is no cycle.
  std::vector<Index> order;
  // Empty iff g is acyclic; otherwise one directed cycle, in edge order (each vertex has an
  // edge to the next, the last to the first).
  std::vector<Index> cycle;
  bool acyclic() const { return cycle.empty(); }
};

// Kahn's algorithm (1962) over the vertices of g; what it cannot order lies on or behind a cycle
// (Property 1). Then one cycle is extracted by walking from the unordered vertex of smallest
// index to an unordered predecessor (the first in the order north, east, south, west), which
// every unordered vertex has, until a vertex repeats. Linear in the cells. Not
// boost::topological_sort: it throws not_a_dag without naming a cycle, and needs a vertex list.
template <typename Graph>
TopologicalOrderOrCycle topological_order_or_cycle(
    const Graph& g, ReadyOrder ready_order = ReadyOrder::first_in_first_out,
    Index first = no_index) {
  const std::size_t n = g.cell_count();
  std::vector<std::uint8_t> in_degree(n, 0);  // of the unordered vertices; 0 for the others
  TopologicalOrderOrCycle result;
  std::vector<Index>& order = result.order;
  order.reserve(g.structure().location_count());
  std::vector<Index> ready;
  std::vector<Index>& pending = ready_order == ReadyOrder::first_in_first_out ? order : ready;
  const auto count_in_degree = [&](Index v) {
    in_degree[v] =
        static_cast<std::uint8_t>(std::popcount(static_cast<unsigned>(g.in_directions(v))));
    return in_degree[v];
  };
  std::size_t vertex_count = 0;
  const auto add_vertex = [&](Index v) {
    ++vertex_count;
    if (count_in_degree(v) == 0) pending.push_back(v);
  };
  if (first != no_index) add_vertex(first);
  for (Index v = 0; v < n; ++v)
    if (v != first && g.has_vertex(v)) add_vertex(v);
  const auto release_successors = [&](Index u) {
    for_each_direction(g.out_directions(u), [&](Direction d) {
      const Index v = g.step(u, d);
      if (--in_degree[v] == 0) pending.push_back(v);
    });
  };
  if (ready_order == ReadyOrder::first_in_first_out) {
    for (std::size_t head = 0; head < order.size(); ++head) release_successors(order[head]);
  } else {
    while (!ready.empty()) {
      const Index u = ready.back();
      ready.pop_back();
      order.push_back(u);
      release_successors(u);
    }
  }
  // Everything ordered: acyclic, without another pass over the cells.
  if (order.size() == vertex_count) return result;
  Index u = no_index;
  for (Index v = 0; v < n && u == no_index; ++v)
    if (in_degree[v] > 0) u = v;
  // Not reached when `first` is a vertex, as it must be; a guard should it not be.
  if (u == no_index) return result;
  std::vector<std::uint32_t> step_seen(n, 0);  // 1 + position in the walk
  std::vector<Index> walk;
  while (step_seen[u] == 0) {
    walk.push_back(u);
    step_seen[u] = static_cast<std::uint32_t>(walk.size());
    const DirectionMask in = g.in_directions(u);
    for (const Direction d : all_directions) {
      if (!(in & direction_bit(d))) continue;
      if (const Index p = g.step(u, d); in_degree[p] > 0) {
        u = p;
        break;
      }
    }
  }
  // walk[step_seen[u] - 1 ..] is the cycle, traversed against the edges.
  result.cycle.assign(walk.rbegin(), walk.rend() - (step_seen[u] - 1));
  return result;
}

}  // namespace termes
