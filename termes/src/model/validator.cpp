#include "termes/model/validator.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <bit>

#include "termes/model/grid.hpp"

namespace termes {

const char* describe(Property p) {
  switch (p) {
    case Property::every_edge_directed:
      return "every pair of neighbours has exactly one direction";
    case Property::acyclic:
      return "no directed cycle";
    case Property::no_opposing_inputs:
      return "no inputs from opposite sides";
    case Property::reaches_exit:
      return "every location reaches an exit";
    case Property::reached_from_start:
      return "the start reaches every location";
    case Property::start_and_exit_roles:
      return "the start only sends, exits only receive";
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
  std::vector<DirectionMask> out, in, steps;        // bit d set: the edge towards Direction d
  std::vector<std::pair<Index, Index>> undirected;  // (west or north cell, its neighbour)
};

EdgeMasks edge_masks(const Structure& s, const Map& map) {
  const std::size_t n = s.cell_count();
  EdgeMasks m{std::vector<DirectionMask>(n, 0),
              std::vector<DirectionMask>(n, 0),
              std::vector<DirectionMask>(n, 0),
              {}};
  // a is west or north of b; with a single column, b == a + 1 is the south neighbour.
  const bool has_east_neighbours = s.cols() > 1;
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    const bool horizontal = has_east_neighbours && b == a + 1;
    const EdgeState state = horizontal ? map.east_state(a) : map.south_state(a);
    const Direction a_to_b = horizontal ? Direction::east : Direction::south;
    const Direction b_to_a = opposite(a_to_b);
    if (state == EdgeState::forward)
      m.out[a] |= direction_bit(a_to_b), m.in[b] |= direction_bit(b_to_a);
    else if (state == EdgeState::backward)
      m.out[b] |= direction_bit(b_to_a), m.in[a] |= direction_bit(a_to_b);
    else
      m.undirected.emplace_back(a, b);
    if (s.traversable(a, b))
      m.steps[a] |= direction_bit(a_to_b), m.steps[b] |= direction_bit(b_to_a);
  });
  return m;
}

// One of the masks, as the function of the cell that EdgesByMask takes.
auto mask_of(const std::vector<DirectionMask>& masks) {
  return [&masks](Index v) { return masks[v]; };
}

class Validator {
 public:
  Validator(const Structure& s, const Map& m, const ValidationOptions& o)
      : s_(s),
        map_(m),
        options_(o),
        n_(static_cast<Index>(s.cell_count())),
        masks_(edge_masks(s, m)) {}

  ValidationReport run() {
    check_every_edge_directed();
    check_acyclic();
    check_no_opposing_inputs();
    check_reaches_exit();
    check_reached_from_start();
    check_roles();
    std::stable_sort(
        report_.violations.begin(), report_.violations.end(),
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
          fmt::format(
              "the edge to its neighbour {} {}", at(b),
              map_.is_conflicting(a, b) ? "is given in both directions" : "has no direction"));
  }

  // Kahn's algorithm and one cycle, over all directed edges (grid.hpp). The ready locations
  // are kept on a stack, for the memory locality explained at reachable_from: only the cycle and
  // the number of locations on or behind cycles are reported, not the order.
  void check_acyclic() {
    const auto all_edges =
        LocationGraph(s_, AnyLocation{}, EdgesByMask{mask_of(masks_.out), mask_of(masks_.in)});
    const TopologicalOrderOrCycle sorted =
        topological_order_or_cycle(all_edges, ReadyOrder::last_in_first_out);
    if (sorted.acyclic()) return;
    const std::vector<Index>& cycle = sorted.cycle;
    const std::size_t ordered = sorted.order.size();
    std::string text;
    for (const Index c : cycle) text += at(c) + " -> ";
    text += at(cycle.front());
    const std::size_t stuck = s_.location_count() - ordered;
    add(Property::acyclic, cycle,
        fmt::format("directed cycle {} ({} location{} lie on or behind cycles)", text, stuck,
                    stuck == 1 ? "" : "s"));
  }

  void check_no_opposing_inputs() {
    constexpr DirectionMask west_east =
                                direction_bit(Direction::west) | direction_bit(Direction::east),
                            north_south =
                                direction_bit(Direction::north) | direction_bit(Direction::south);
    for (Index i = 0; i < n_; ++i) {
      const DirectionMask in = masks_.in[i];
      if ((in & west_east) != west_east && (in & north_south) != north_south) continue;
      for (const auto& [a, b] : {std::pair{Direction::west, Direction::east},
                                 std::pair{Direction::north, Direction::south}}) {
        if (!(in & direction_bit(a)) || !(in & direction_bit(b))) continue;
        add(Property::no_opposing_inputs, {i, step(i, a), step(i, b)},
            fmt::format("inputs from both its {} neighbour {} and its {} neighbour {}",
                        to_string(a), at(step(i, a)), to_string(b), at(step(i, b))));
      }
    }
  }

  // Search along traversable directed edges, forwards from the start or backwards from all
  // exits. Returns the visited flags.
  std::vector<std::uint8_t> traversable_search(std::span<const Index> sources,
                                               bool backwards) const {
    const auto along = [this](const std::vector<DirectionMask>& edges) {
      return [this, &edges](Index v) {
        return static_cast<DirectionMask>(masks_.steps[v] & edges[v]);
      };
    };
    const auto& forward = masks_.out;
    const auto& backward = masks_.in;
    return reachable_from(LocationGraph(s_, AnyLocation{},
                                        backwards ? EdgesByMask{along(backward), along(forward)}
                                                  : EdgesByMask{along(forward), along(backward)}),
                          sources);
  }

  void check_reaches_exit() {
    const auto seen = traversable_search(s_.exits(), true);
    for (Index i = 0; i < n_; ++i)
      if (s_.is_location(i) && !seen[i])
        add(Property::reaches_exit, {i},
            "no exit can be reached from here along traversable edges");
  }

  void check_reached_from_start() {
    const Index start = s_.start();
    const auto seen = traversable_search({&start, 1}, false);
    for (Index i = 0; i < n_; ++i)
      if (s_.is_location(i) && !seen[i])
        add(Property::reached_from_start, {i},
            fmt::format("not reachable from the start {} along traversable edges", at(s_.start())));
  }

  void check_roles() {
    const Index st = s_.start();
    for (const Direction d : all_directions)
      if (map_.incoming(s_, st, d))
        add(Property::start_and_exit_roles, {st, s_.neighbour(st, d)},
            fmt::format("the start has an incoming edge from {}", at(s_.neighbour(st, d))));
    for (const Index e : s_.exits())
      for (const Direction d : all_directions)
        if (map_.outgoing(s_, e, d))
          add(Property::start_and_exit_roles, {e, s_.neighbour(e, d)},
              fmt::format("the exit has an outgoing edge to {}", at(s_.neighbour(e, d))));
  }

  // The neighbour of u in direction d, which the masks say exists.
  Index step(Index u, Direction d) const { return termes::step(s_.cols(), u, d); }

  const Structure& s_;
  const Map& map_;
  const ValidationOptions& options_;
  const Index n_;
  const EdgeMasks masks_;
  ValidationReport report_;
};

}  // namespace

ValidationReport validate_map(const Structure& structure, const Map& map,
                              const ValidationOptions& options) {
  return Validator(structure, map, options).run();
}

}  // namespace termes
