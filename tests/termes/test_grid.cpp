// The grid layer (termes/model/grid.hpp) on one small structure, with exact expected outputs:
//   1S 1  3        cells 0 1 2
//   1  2  1E             3 4 5
// Traversable: 0-1, 0-3, 1-4, 3-4, 4-5 (2 is a tower of height 3, steep on both sides).
#include <catch2/catch.hpp>

#include <utility>
#include <vector>

#include <boost/graph/breadth_first_search.hpp>

#include "termes/model/grid.hpp"
#include "termes/model/map.hpp"

using namespace termes;

namespace {

Structure two_by_three() {
  Structure s(2, 3);
  const Height heights[] = {1, 1, 3, 1, 2, 1};
  for (Index i = 0; i < 6; ++i) s.set_height(i, heights[i]);
  s.set_start(0);
  s.add_exit(5);
  return s;
}

Map map_of(const Structure& s, const std::vector<std::pair<Index, Index>>& edges) {
  Map map(s);
  for (const auto& [from, to] : edges) map.set_edge(from, to);
  return map;
}

auto map_edges(const Map& map) {
  return [&map](Index from, Direction, Index to) { return map.points(from, to); };
}

}  // namespace

TEST_CASE("grid: directions, their masks and direction_between", "[grid]") {
  const Structure s = two_by_three();
  CHECK(direction_bit(Direction::north) == 1);
  CHECK(direction_bit(Direction::west) == 8);
  CHECK(clockwise(Direction::north) == Direction::east);
  CHECK(clockwise(Direction::west) == Direction::north);
  std::vector<Direction> visited;
  for_each_direction(direction_bit(Direction::west) | direction_bit(Direction::east),
                     [&](Direction d) { visited.push_back(d); });
  CHECK(visited == std::vector<Direction>{Direction::east, Direction::west});
  CHECK(direction_between(s, 1, 2) == Direction::east);
  CHECK(direction_between(s, 1, 0) == Direction::west);
  CHECK(direction_between(s, 1, 4) == Direction::south);
  CHECK(direction_between(s, 4, 1) == Direction::north);
  CHECK(step(s.cols(), 4, Direction::north) == 1);
  CHECK(step(s.cols(), 4, Direction::west) == 3);
  // One column: the south neighbour is at index + 1 too.
  const Structure column(3, 1);
  CHECK(direction_between(column, 1, 2) == Direction::south);
  CHECK(direction_between(column, 1, 0) == Direction::north);
}

TEST_CASE("grid: the neighbourhood of a location", "[grid]") {
  const Structure s = two_by_three();
  const Neighbourhood n = neighbourhood(s, 1);
  CHECK(n.location == 1);
  CHECK(n.neighbours == std::array<Index, 4>{no_index, 2, 4, 0});
  CHECK(n.present == 14);      // east, south, west
  CHECK(n.traversable == 12);  // south, west
  CHECK(!n.is_start);
  CHECK(neighbourhood(s, 0).is_start);
  CHECK(neighbourhood(s, 5).is_exit);
  CHECK(neighbourhood(s, 5).traversable == direction_bit(Direction::west));
}

TEST_CASE("grid: the location graph is a Boost.Graph incidence graph", "[grid]") {
  const Structure s = two_by_three();
  const auto g = traversable_graph(s);
  std::vector<std::pair<Index, Index>> edges;
  for (auto [e, end] = out_edges(Index{4}, g); e != end; ++e)
    edges.emplace_back(source(*e, g), target(*e, g));
  CHECK(edges == std::vector<std::pair<Index, Index>>{{4, 1}, {4, 5}, {4, 3}});
  CHECK(out_degree(Index{4}, g) == 3);
  CHECK(out_degree(Index{2}, g) == 0);
  CHECK(g.in_directions(4) == 11);  // north, east, west

  // boost::breadth_first_visit with the byte colour map.
  std::vector<std::uint8_t> colors(s.cell_count(), boost::white_color);
  std::vector<Index> discovered;
  struct Recorder : boost::default_bfs_visitor {
    std::vector<Index>* discovered;
    void discover_vertex(Index v, const decltype(g)&) const { discovered->push_back(v); }
  };
  boost::queue<Index> queue;
  boost::breadth_first_visit(g, Index{0}, queue, Recorder{{}, &discovered},
                             ByteColorMap(colors.data()));
  CHECK(discovered == std::vector<Index>{0, 1, 3, 4, 5});

  // A vertex filter: without location 4, only 0, 1 and 3 are connected.
  const LocationGraph without_4(
      s, [](Index v) { return v != 4; }, TraversableStep{&s});
  CHECK(without_4.has_vertex(3));
  CHECK(!without_4.has_vertex(4));
  CHECK(without_4.out_directions(1) == direction_bit(Direction::west));
  CHECK(reachable_from(without_4, Index{0}) == std::vector<std::uint8_t>{1, 1, 0, 1, 0, 0});

  // Edges by mask: only the eastward steps.
  const auto east = [&s](Index v) {
    return static_cast<DirectionMask>(neighbourhood(s, v).present & direction_bit(Direction::east));
  };
  const auto west = [&s](Index v) {
    return static_cast<DirectionMask>(neighbourhood(s, v).present & direction_bit(Direction::west));
  };
  const LocationGraph eastward(s, AnyLocation{}, EdgesByMask{east, west});
  CHECK(reachable_from(eastward, Index{0}) == std::vector<std::uint8_t>{1, 1, 1, 0, 0, 0});
  CHECK(eastward.in_directions(1) == direction_bit(Direction::west));
}

TEST_CASE("grid: searches over the traversable graph", "[grid]") {
  const Structure s = two_by_three();
  const auto g = traversable_graph(s);
  CHECK(reachable_from(g, Index{0}) == std::vector<std::uint8_t>{1, 1, 0, 1, 1, 1});
  CHECK(breadth_first_distances(g, Index{0}) ==
        std::vector<std::uint32_t>{0, 1, unreached_distance, 1, 2, 3});
  const std::vector<Index> exits{5, 3};
  CHECK(breadth_first_distances(g, exits) ==
        std::vector<std::uint32_t>{1, 2, unreached_distance, 0, 1, 0});

  BreadthFirstSearcher searcher(s.cell_count());
  std::vector<std::pair<Index, Index>> tree;
  CHECK(searcher.search(g, Index{0},
                        [&](Index parent, Index child) { tree.emplace_back(parent, child); }) == 5);
  CHECK(tree == std::vector<std::pair<Index, Index>>{{0, 1}, {0, 3}, {1, 4}, {4, 5}});
  CHECK(std::vector<Index>(searcher.discovered().begin(), searcher.discovered().end()) ==
        std::vector<Index>{0, 1, 3, 4, 5});
  // Reusable: the colours were reset.
  CHECK(searcher.search(g, Index{5}) == 5);
}

TEST_CASE("grid: topological order or cycle", "[grid]") {
  const Structure s = two_by_three();
  const Map acyclic = map_of(s, {{0, 1}, {0, 3}, {1, 2}, {1, 4}, {3, 4}, {4, 5}, {2, 5}});
  const LocationGraph g(s, AnyLocation{}, map_edges(acyclic));
  const TopologicalOrderOrCycle fifo = topological_order_or_cycle(g);
  CHECK(fifo.acyclic());
  CHECK(fifo.order == std::vector<Index>{0, 1, 3, 2, 4, 5});
  const TopologicalOrderOrCycle lifo = topological_order_or_cycle(g, ReadyOrder::last_in_first_out);
  CHECK(lifo.acyclic());
  CHECK(lifo.order == std::vector<Index>{0, 3, 1, 4, 2, 5});

  // `first` goes first among the sources: here 2 and 4 have no incoming edge.
  const Map two_sources = map_of(s, {{1, 0}, {3, 0}, {2, 1}, {4, 1}, {4, 3}, {4, 5}, {2, 5}});
  const LocationGraph h(s, AnyLocation{}, map_edges(two_sources));
  CHECK(topological_order_or_cycle(h).order == std::vector<Index>{2, 4, 1, 5, 3, 0});
  CHECK(topological_order_or_cycle(h, ReadyOrder::first_in_first_out, 4).order ==
        std::vector<Index>{4, 2, 3, 5, 1, 0});

  // The square 0 -> 1 -> 4 -> 3 -> 0; 2 and 5 lie behind it.
  const Map cyclic = map_of(s, {{0, 1}, {1, 4}, {4, 3}, {3, 0}, {1, 2}, {2, 5}, {4, 5}});
  const TopologicalOrderOrCycle sorted =
      topological_order_or_cycle(LocationGraph(s, AnyLocation{}, map_edges(cyclic)));
  CHECK(!sorted.acyclic());
  CHECK(sorted.order.empty());
  CHECK(sorted.cycle == std::vector<Index>{1, 4, 3, 0});
}
