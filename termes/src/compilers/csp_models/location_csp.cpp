// Location-CSP (Sec. 5) on the csp/ engine; see termes/compilers/csp_models/location_csp.hpp.
#include "termes/compilers/csp_models/location_csp.hpp"

#include <fmt/format.h>

namespace termes {

LocationCspModel::LocationCspModel(const Structure& structure, AcyclicityCheck acyclicity,
                                   StopCondition* building_limits)
    : MapCspModel(structure, acyclicity, building_limits),
      variable_of_(structure.cell_count(), ~std::uint32_t{0}) {
  csp::Model& model = csp_model();
  model.reserve(structure.location_count(), 2 * structure.location_count());
  const GridNeighbours grid(structure);
  for (Index v = 0; v < structure.cell_count(); ++v) {
    if (!structure.is_location(v)) continue;
    if (stop_building()) return;
    const Neighbourhood here = neighbourhood(grid, v);
    const std::vector<DirectionMask> choices = locally_valid_choices(here);
    if (choices.empty()) {
      mark_unbuildable(explain_no_valid_choice(structure, v, here));
      return;
    }
    std::vector<csp::Value> values(choices.begin(), choices.end());
    variable_of_[v] = model.add_variable(format_cell(structure, v), std::move(values)).index;
    location_of_.push_back(v);
    present_.push_back(here.present);
  }
  // Neighbours agree on their shared edge: exactly one of them has it as an outgoing edge.
  for_each_adjacent_pair(structure, [&](Index a, Index b) {
    if (stop_building()) return;
    const unsigned toward_b = static_cast<unsigned>(direction_between(structure, a, b));
    const unsigned toward_a = static_cast<unsigned>(opposite(static_cast<Direction>(toward_b)));
    model.add_binary(
        location_variable(a), location_variable(b),
        [toward_b, toward_a](csp::Value va, csp::Value vb) {
          return (((va >> toward_b) ^ (vb >> toward_a)) & 1) != 0;
        },
        fmt::format("edge {}-{}", format_cell(structure, a), format_cell(structure, b)));
  });
  add_shared_constraints();
}

std::size_t LocationCspModel::directed_edges(csp::Variable x, csp::Value v,
                                             std::array<DirectedEdge, 4>& edges) const {
  const Index here = location_of_[x.index];
  std::size_t count = 0;
  for (const Direction d : all_directions) {
    if (!(present_[x.index] & direction_bit(d))) continue;
    const Index n = structure().neighbour(here, d);
    edges[count++] = (v & direction_bit(d)) ? DirectedEdge{here, n} : DirectedEdge{n, here};
  }
  return count;
}

// The edge from -> to is outgoing at `from` and incoming at `to`: remove such values from both.
bool LocationCspModel::forbid_edge(csp::Pruner& pruner, Index from, Index to) const {
  const DirectionMask toward_to = direction_bit(direction_between(structure(), from, to));
  const DirectionMask toward_from = direction_bit(direction_between(structure(), to, from));
  const auto remove_where = [&](Index location, auto&& directs_from_to) {
    const csp::Variable x = location_variable(location);
    for (const csp::Value v : pruner.domains().values(x))
      if (directs_from_to(static_cast<DirectionMask>(v)) && !pruner.remove(x, v)) return false;
    return true;
  };
  return remove_where(from, [&](DirectionMask out) { return (out & toward_to) != 0; }) &&
         remove_where(to, [&](DirectionMask out) { return (out & toward_from) == 0; });
}

std::uint64_t LocationCspModel::closeness_to_start(csp::Variable x) const {
  return start_distance()[location_of_[x.index]];
}

std::string LocationCspModel::search_space() const {
  return fmt::format("in/out edge combinations to the {} locations", location_of_.size());
}

std::unique_ptr<Compiler> make_location_csp_compiler() {
  return std::make_unique<MapCspCompiler<LocationCspModel>>(
      "location-csp",
      "Location-CSP (Sec. 5): a variable per location (its in/out edges), neighbours agree; "
      "complete",
      "Location-CSP (Sec. 5)");
}

}  // namespace termes
