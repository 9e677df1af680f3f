// Edge-CSP (Sec. 4) on the csp/ engine; see termes/compilers/csp_models/edge_csp.hpp.
#include "termes/compilers/csp_models/edge_csp.hpp"

#include <fmt/format.h>

namespace termes {

namespace {

// The sink/source condition (fact 4 of docs/compilers.md) on partial assignments. Sec. 4 checks it once all edges of
// a location are assigned; only the traversable ones matter, so its scope is the traversable
// edges and it checks both endpoints whenever one of them gets fixed: the location fails as soon as no traversable edge can still point in (unless
// it is the start) or out (unless it is an exit), which is exactly the moment its last such
// edge is assigned. Stateless: it reads the current domains.
class SinkSourceCondition final : public csp::PartialConstraint {
 public:
  SinkSourceCondition(const EdgeCspModel& model, std::vector<csp::Variable> scope)
      : PartialConstraint("sink/source condition", std::move(scope)), model_(model) {
    const Structure& s = model.structure();
    neighbourhoods_.resize(s.cell_count());
    const GridNeighbours grid(s);
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) neighbourhoods_[i] = neighbourhood(grid, i);
  }

  bool on_assign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    std::array<DirectedEdge, 4> edge;
    model_.directed_edges(x, v, edge);
    return satisfiable_at(domains, edge[0].from) && satisfiable_at(domains, edge[0].to);
  }

 private:
  bool satisfiable_at(const csp::DomainView& domains, Index location) const {
    const Neighbourhood& here = neighbourhoods_[location];
    DirectionMask can_be_incoming = 0, can_be_outgoing = 0;
    for (const Direction d : all_directions) {
      if (!(here.traversable & direction_bit(d))) continue;
      const csp::Variable edge = *model_.edge_variable(location, d);
      const csp::Value in = EdgeCspModel::incoming_value(d);
      if (domains.contains(edge, in)) can_be_incoming |= direction_bit(d);
      if (domains.contains(edge, 1 - in)) can_be_outgoing |= direction_bit(d);
    }
    return sink_source_satisfiable(here, can_be_incoming, can_be_outgoing);
  }

  const EdgeCspModel& model_;
  std::vector<Neighbourhood> neighbourhoods_;  // per cell
};

// The values an edge between a (west/north) and b may take: edges at the start point out of it,
// edges at an exit into it (Property 5).
std::vector<csp::Value> allowed_directions(const Structure& s, Index a, Index b) {
  const bool forward_allowed = !s.is_start(b) && !s.is_exit(a);
  const bool backward_allowed = !s.is_start(a) && !s.is_exit(b);
  std::vector<csp::Value> values;
  if (forward_allowed) values.push_back(EdgeCspModel::forward);
  if (backward_allowed) values.push_back(EdgeCspModel::backward);
  return values;
}

}  // namespace

EdgeCspModel::EdgeCspModel(const Structure& structure, AcyclicityCheck acyclicity,
                           StopCondition* building_limits)
    : MapCspModel(structure, acyclicity, building_limits),
      east_variable_of_(structure.cell_count(), no_variable),
      south_variable_of_(structure.cell_count(), no_variable) {
  // A location where no combination of its edges can work is refused before the search: the
  // sink/source check below would only see it once all its edges are assigned (Sec. 4), after
  // possibly exponential work elsewhere.
  if (!check_local_validity()) return;
  csp::Model& model = csp_model();
  model.reserve(2 * structure.location_count(), 2 * structure.location_count());
  bool feasible = true;
  for_each_adjacent_pair(structure, [&](Index a, Index b) {
    if (!feasible || stop_building()) return;
    std::vector<csp::Value> values = allowed_directions(structure, a, b);
    if (values.empty()) {
      mark_unbuildable(fmt::format(
          "the exits {} and {} are neighbours: the edge between them would have to point into "
          "both (an exit has only incoming edges)",
          format_cell(structure, a), format_cell(structure, b)));
      feasible = false;
      return;
    }
    const csp::Variable x = model.add_variable(
        fmt::format("{}-{}", format_cell(structure, a), format_cell(structure, b)),
        std::move(values));
    (direction_between(structure, a, b) == Direction::east ? east_variable_of_
                                                           : south_variable_of_)[a] = x.index;
    ends_.push_back({a, b});
  });
  if (!feasible || stop_building()) return;

  // Property 2: the edges from opposite sides of a location do not both point into it.
  for (Index v = 0; v < structure.cell_count(); ++v) {
    if (!structure.is_location(v)) continue;
    if (stop_building()) return;
    for (const auto& [first, second] : {std::pair{Direction::west, Direction::east},
                                        std::pair{Direction::north, Direction::south}}) {
      const auto x = edge_variable(v, first), y = edge_variable(v, second);
      if (!x || !y) continue;
      model.add_forbidden_pairs(*x, *y, {{incoming_value(first), incoming_value(second)}},
                                fmt::format("Property 2 at {} ({}/{})", format_cell(structure, v),
                                            to_string(first), to_string(second)));
    }
  }
  // Only traversable edges can change whether the sink/source condition can still be met.
  std::vector<csp::Variable> traversable_edges;
  for (std::uint32_t k = 0; k < edge_count(); ++k)
    if (structure.traversable(ends_[k].west_or_north, ends_[k].east_or_south))
      traversable_edges.push_back(csp::Variable{k});
  model.add_partial(std::make_unique<SinkSourceCondition>(*this, std::move(traversable_edges)));
  add_shared_constraints();
}

std::optional<csp::Variable> EdgeCspModel::edge_variable(Index location, Direction d) const {
  const Index n = structure().neighbour(location, d);
  if (n == no_index) return std::nullopt;
  std::uint32_t index = no_variable;
  switch (d) {
    case Direction::east:
      index = east_variable_of_[location];
      break;
    case Direction::south:
      index = south_variable_of_[location];
      break;
    case Direction::west:
      index = east_variable_of_[n];
      break;
    case Direction::north:
      index = south_variable_of_[n];
      break;
  }
  if (index == no_variable) return std::nullopt;
  return csp::Variable{index};
}

std::size_t EdgeCspModel::directed_edges(csp::Variable x, csp::Value v,
                                         std::array<DirectedEdge, 4>& edges) const {
  const Ends& e = ends_[x.index];
  edges[0] = v == forward ? DirectedEdge{e.west_or_north, e.east_or_south}
                          : DirectedEdge{e.east_or_south, e.west_or_north};
  return 1;
}

bool EdgeCspModel::forbid_edge(csp::Pruner& pruner, Index from, Index to) const {
  const Direction d = direction_between(structure(), from, to);
  return pruner.remove(*edge_variable(from, d), 1 - incoming_value(d));
}

std::uint64_t EdgeCspModel::closeness_to_start(csp::Variable x) const {
  const Ends& e = ends_[x.index];
  return std::uint64_t{start_distance()[e.west_or_north]} + start_distance()[e.east_or_south];
}

std::string EdgeCspModel::search_space() const {
  return fmt::format("directions to the {} edges", edge_count());
}

std::unique_ptr<Compiler> make_edge_csp_compiler() {
  return std::make_unique<MapCspCompiler<EdgeCspModel>>(
      "edge-csp",
      "Edge-CSP (Sec. 4): a variable per edge, forward checking of Property 2, incremental cycle "
      "check; complete",
      "Edge-CSP (Sec. 4)");
}

}  // namespace termes
