// The dynamic topological order (Pearce & Kelly 2006) behind the CSP compilers' cycle check,
// against a naive checker: random insertions and LIFO removals on small grids; an insertion is
// refused exactly when the head already reaches the tail, and the order stays topological.
#include <catch2/catch.hpp>

#include <vector>

#include "termes/compilers/csp_models/dynamic_topological_order.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"

using namespace termes;

namespace {

// Whether `to` reaches `from` along the edges present: the naive cycle test for from -> to.
bool reaches(const Structure& s, const DynamicTopologicalOrder& order, Index from, Index to) {
  std::vector<std::uint8_t> seen(s.cell_count(), 0);
  std::vector<Index> stack{to};
  seen[to] = 1;
  while (!stack.empty()) {
    const Index v = stack.back();
    stack.pop_back();
    if (v == from) return true;
    for (const Direction d : all_directions)
      if (order.outgoing(v) & direction_bit(d)) {
        const Index w = s.neighbour(v, d);
        if (!seen[w]) seen[w] = 1, stack.push_back(w);
      }
  }
  return false;
}

bool order_is_topological(const Structure& s, const DynamicTopologicalOrder& order) {
  for (Index v = 0; v < s.cell_count(); ++v) {
    if (!s.is_location(v)) continue;
    for (const Direction d : all_directions)
      if ((order.outgoing(v) & direction_bit(d)) &&
          order.position(v) >= order.position(s.neighbour(v, d)))
        return false;
  }
  return true;
}

std::vector<Index> row_major_locations(const Structure& s) {
  std::vector<Index> locations;
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.is_location(i)) locations.push_back(i);
  return locations;
}

}  // namespace

TEST_CASE("direction_between: rows before columns, also in one-column grids", "[cycle-check]") {
  const Structure column = parse_structure("1S\n1\n1E\n", "test");
  CHECK(direction_between(column, 0, 1) == Direction::south);
  CHECK(direction_between(column, 2, 1) == Direction::north);
  const Structure row = parse_structure("1S 1 1E\n", "test");
  CHECK(direction_between(row, 0, 1) == Direction::east);
  CHECK(direction_between(row, 2, 1) == Direction::west);
}

TEST_CASE("a 2x2 square: the fourth edge of a directed square closes a cycle", "[cycle-check]") {
  const Structure s = parse_structure("1S 1\n1 1E\n", "test");
  const std::vector<Index> order{3, 2, 1, 0};  // everything backwards: every insertion reorders
  DynamicTopologicalOrder topo(s, order);
  CHECK(topo.add_edge(0, 1));
  CHECK(topo.add_edge(1, 3));
  CHECK(topo.add_edge(3, 2));
  CHECK_FALSE(topo.add_edge(2, 0));
  CHECK_FALSE(topo.has_edge(2, 0));
  CHECK_FALSE(topo.add_edge(1, 0));  // the reverse of a present edge: a 2-cycle
  CHECK(order_is_topological(s, topo));
  CHECK(topo.reorderings() > 0);
  topo.remove_edge(1, 3);
  CHECK(topo.add_edge(2, 0));  // no cycle any more
  CHECK(order_is_topological(s, topo));
}

TEST_CASE("random insertions and LIFO removals agree with a naive reachability test",
          "[cycle-check]") {
  Random random(20261214);
  const Structure grids[] = {
      parse_structure("1S 1 1 1\n1 1 1 1\n1 1 1 1\n1 1 1 1E\n", "test"),
      parse_structure("1S 1 . 1 1\n1 1 1 1 1\n1 . 1 . 1\n1 1 1 1 1E\n", "test"),
      parse_structure("1S\n1\n1\n1E\n", "test")};
  std::uint64_t refused = 0, accepted = 0;
  for (const Structure& s : grids) {
    std::vector<Index> initial = row_major_locations(s);
    for (int round = 0; round < 300; ++round) {
      // A random starting order.
      for (std::size_t k = initial.size(); k > 1; --k)
        std::swap(initial[k - 1], initial[random.below(k)]);
      DynamicTopologicalOrder topo(s, initial);
      std::vector<std::pair<Index, Index>> added;
      for (int step = 0; step < 60; ++step) {
        if (!added.empty() && random.below(4) == 0) {
          topo.remove_edge(added.back().first, added.back().second);
          added.pop_back();
          continue;
        }
        const Index from = initial[random.below(initial.size())];
        const Direction d = all_directions[random.below(4)];
        const Index to = s.neighbour(from, d);
        if (to == no_index || topo.has_edge(from, to)) continue;
        const bool closes_cycle = topo.has_edge(to, from) || reaches(s, topo, from, to);
        const bool added_edge = topo.add_edge(from, to);
        REQUIRE(added_edge == !closes_cycle);
        REQUIRE(topo.has_edge(from, to) == added_edge);
        if (added_edge)
          added.emplace_back(from, to), ++accepted;
        else
          ++refused;
        REQUIRE(order_is_topological(s, topo));
      }
    }
  }
  CHECK(refused > 100);
  CHECK(accepted > 1000);
}
