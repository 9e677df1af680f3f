#include "termes/model/validator.hpp"

#include <algorithm>
#include <bit>
#include <fmt/format.h>

namespace termes {

const char* describe(Property p) {
  switch (p) {
    case Property::every_edge_directed: return "every pair of neighbours has exactly one direction";
    case Property::acyclic: return "no directed cycle";
    case Property::no_opposing_inputs: return "no inputs from opposite sides";
    case Property::reaches_exit: return "every location reaches an exit";
    case Property::reached_from_start: return "the start reaches every location";
    case Property::start_and_exit_roles: return "the start only sends, exits only receive";
  }
  return "?";
}

bool ValidationReport::valid() const { return total() == 0; }

std::uint64_t ValidationReport::total() const {
  std::uint64_t t = 0;
  for (const auto c : counts) t += c;
  return t;
}

std::vector<std::string> ValidationReport::lines(std::size_t limit) const {
  std::vector<std::string> out;
  for (const Violation& v : violations) {
    if (out.size() >= limit) break;
    out.push_back(fmt::format("property {} at {}: {}", static_cast<int>(v.property),
                              format_cell(v.locations.front()), v.message));
  }
  return out;
}

std::string ValidationReport::summary() const {
  if (valid()) return "valid map";
  std::string parts;
  for (std::size_t p = 0; p < property_count; ++p) {
    if (counts[p] == 0) continue;
    if (!parts.empty()) parts += ", ";
    parts += fmt::format("property {}: {}", p, counts[p]);
  }
  return fmt::format("invalid map: {} violation{} ({})", total(), total() == 1 ? "" : "s", parts);
}

namespace {

// Per location, which of its four edges leave it, enter it, and can be traversed, and the pairs
// of neighbours without exactly one direction: one pass over the map's packed edge states, so
// that the checks below touch one byte per cell and neighbour.
struct EdgeMasks {
  std::vector<std::uint8_t> out, in, steps;  // bit d set: the edge towards Direction d
  std::vector<std::pair<Index, Index>> undirected;  // (west or north cell, its neighbour)
};

std::uint8_t bit(Direction d) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(d)); }

EdgeMasks edge_masks(const Structure& s, const Map& map) {
  const std::size_t n = s.cell_count();
  EdgeMasks m{std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 0),
              std::vector<std::uint8_t>(n, 0), {}};
  // a is west or north of b; with a single column, b == a + 1 is the south neighbour.
  const bool has_east_neighbours = s.cols() > 1;
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    const bool horizontal = has_east_neighbours && b == a + 1;
    const EdgeState state = horizontal ? map.east_state(a) : map.south_state(a);
    const Direction a_to_b = horizontal ? Direction::east : Direction::south;
    const Direction b_to_a = opposite(a_to_b);
    if (state == EdgeState::forward) m.out[a] |= bit(a_to_b), m.in[b] |= bit(b_to_a);
    else if (state == EdgeState::backward) m.out[b] |= bit(b_to_a), m.in[a] |= bit(a_to_b);
    else m.undirected.emplace_back(a, b);
    if (s.traversable(a, b)) m.steps[a] |= bit(a_to_b), m.steps[b] |= bit(b_to_a);
  });
  return m;
}

class Validator {
 public:
  Validator(const Structure& s, const Map& m, const ValidationOptions& o)
      : s_(s), map_(m), options_(o), n_(static_cast<Index>(s.cell_count())),
        masks_(edge_masks(s, m)),
        offset_{-static_cast<std::int64_t>(s.cols()), 1, static_cast<std::int64_t>(s.cols()), -1} {}

  ValidationReport run() {
    check_every_edge_directed();
    check_acyclic();
    check_no_opposing_inputs();
    check_reaches_exit();
    check_reached_from_start();
    check_roles();
    std::stable_sort(report_.violations.begin(), report_.violations.end(),
                     [](const Violation& a, const Violation& b) { return a.property < b.property; });
    return std::move(report_);
  }

 private:
  void add(Property p, const std::vector<Index>& locations, std::string message) {
    auto& count = report_.counts[static_cast<std::size_t>(p)];
    ++count;
    if (count > options_.max_listed_per_property) return;
    std::vector<Cell> cells;
    for (const Index i : locations) cells.push_back(s_.cell(i));
    report_.violations.push_back({p, std::move(cells), std::move(message)});
  }
  std::string at(Index i) const { return format_cell(s_, i); }

  void check_every_edge_directed() {
    for (const auto& [a, b] : masks_.undirected)
      add(Property::every_edge_directed, {a, b},
          fmt::format("the edge to its neighbour {} {}", at(b),
                      map_.is_conflicting(a, b) ? "is given in both directions"
                                                : "has no direction"));
  }

  // Kahn's algorithm (1962) over all directed edges; what it cannot order lies on or behind a
  // cycle. One cycle is then extracted by walking predecessors among the unordered locations.
  // The ready locations are kept on a stack, not in a queue: any order is a topological order,
  // and depth first stays among nearby cells, where a breadth-first wave across a 4096-wide grid
  // touches a different memory page at every step.
  void check_acyclic() {
    std::vector<std::uint8_t> in_degree(n_, 0);
    std::vector<Index> ready;
    for (Index i = 0; i < n_; ++i) {
      if (!s_.is_location(i)) continue;
      in_degree[i] = static_cast<std::uint8_t>(std::popcount(masks_.in[i]));
      if (in_degree[i] == 0) ready.push_back(i);
    }
    std::size_t ordered = 0;
    while (!ready.empty()) {
      const Index u = ready.back();
      ready.pop_back();
      ++ordered;
      for_each_direction(masks_.out[u], [&](Direction d) {
        const Index v = step(u, d);
        if (--in_degree[v] == 0) ready.push_back(v);
      });
    }
    if (ordered == s_.location_count()) return;
    // Every unordered location has an unordered predecessor: walk back until a repeat.
    Index u = no_index;
    for (Index i = 0; i < n_ && u == no_index; ++i)
      if (s_.is_location(i) && in_degree[i] > 0) u = i;
    std::vector<std::uint32_t> step_seen(n_, 0);
    std::vector<Index> walk;
    while (step_seen[u] == 0) {
      walk.push_back(u);
      step_seen[u] = static_cast<std::uint32_t>(walk.size());
      for (const Direction d : all_directions) {
        const Index p = s_.neighbour(u, d);
        if (p != no_index && map_.points(p, u) && in_degree[p] > 0) {
          u = p;
          break;
        }
      }
    }
    // walk[step_seen[u]-1 ..] is the cycle, traversed against the edges; report it forwards.
    std::vector<Index> cycle(walk.begin() + (step_seen[u] - 1), walk.end());
    std::reverse(cycle.begin(), cycle.end());
    std::string text;
    for (const Index c : cycle) text += at(c) + " -> ";
    text += at(cycle.front());
    const std::size_t stuck = s_.location_count() - ordered;
    add(Property::acyclic, cycle,
        fmt::format("directed cycle {} ({} location{} lie on or behind cycles)", text, stuck, stuck == 1 ? "" : "s"));
  }

  void check_no_opposing_inputs() {
    constexpr std::uint8_t west_east = (1u << 1) | (1u << 3), north_south = (1u << 0) | (1u << 2);
    for (Index i = 0; i < n_; ++i) {
      const std::uint8_t in = masks_.in[i];
      if ((in & west_east) != west_east && (in & north_south) != north_south) continue;
      for (const auto& [a, b] : {std::pair{Direction::west, Direction::east},
                                 std::pair{Direction::north, Direction::south}}) {
        if (!(in & bit(a)) || !(in & bit(b))) continue;
        add(Property::no_opposing_inputs, {i, step(i, a), step(i, b)},
            fmt::format("inputs from both its {} neighbour {} and its {} neighbour {}",
                        to_string(a), at(step(i, a)), to_string(b), at(step(i, b))));
      }
    }
  }

  // Search along traversable directed edges, forwards from the start or backwards from all
  // exits (depth first, for the memory locality explained at check_acyclic). Returns the
  // visited flags.
  std::vector<std::uint8_t> traversable_search(const std::vector<Index>& sources, bool backwards) {
    std::vector<std::uint8_t> seen(n_, 0);
    std::vector<Index> stack(sources);
    for (const Index v : sources) seen[v] = 1;
    while (!stack.empty()) {
      const Index u = stack.back();
      stack.pop_back();
      const auto moves = static_cast<std::uint8_t>(masks_.steps[u] & (backwards ? masks_.in[u] : masks_.out[u]));
      for_each_direction(moves, [&](Direction d) {
        const Index v = step(u, d);
        if (!seen[v]) seen[v] = 1, stack.push_back(v);
      });
    }
    return seen;
  }

  void check_reaches_exit() {
    const auto seen = traversable_search(s_.exits(), true);
    for (Index i = 0; i < n_; ++i)
      if (s_.is_location(i) && !seen[i])
        add(Property::reaches_exit, {i},
            "no exit can be reached from here along traversable edges");
  }

  void check_reached_from_start() {
    const auto seen = traversable_search({s_.start()}, false);
    for (Index i = 0; i < n_; ++i)
      if (s_.is_location(i) && !seen[i])
        add(Property::reached_from_start, {i},
            fmt::format("not reachable from the start {} along traversable edges",
                        at(s_.start())));
  }

  void check_roles() {
    const Index st = s_.start();
    for (const Direction d : all_directions)
      if (map_.incoming(s_, st, d))
        add(Property::start_and_exit_roles, {st, s_.neighbour(st, d)},
            fmt::format("the start has an incoming edge from {}",
                        at(s_.neighbour(st, d))));
    for (const Index e : s_.exits())
      for (const Direction d : all_directions)
        if (map_.outgoing(s_, e, d))
          add(Property::start_and_exit_roles, {e, s_.neighbour(e, d)},
              fmt::format("the exit has an outgoing edge to {}",
                          at(s_.neighbour(e, d))));
  }

  // The neighbour of u in direction d, which the masks say exists.
  Index step(Index u, Direction d) const {
    return static_cast<Index>(static_cast<std::int64_t>(u) + offset_[static_cast<unsigned>(d)]);
  }
  template <typename F>
  static void for_each_direction(std::uint8_t mask, F&& f) {
    for (; mask != 0; mask &= static_cast<std::uint8_t>(mask - 1))
      f(static_cast<Direction>(std::countr_zero(mask)));
  }

  const Structure& s_;
  const Map& map_;
  const ValidationOptions& options_;
  const Index n_;
  const EdgeMasks masks_;
  const std::array<std::int64_t, 4> offset_;  // index difference to the neighbour, per direction
  ValidationReport report_;
};

}  // namespace

ValidationReport validate_map(const Structure& structure, const Map& map,
                              const ValidationOptions& options) {
  return Validator(structure, map, options).run();
}

}  // namespace termes
