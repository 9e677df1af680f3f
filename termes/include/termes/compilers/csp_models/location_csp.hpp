// Location-CSP (Sec. 5): the map as a constraint satisfaction problem with one variable per
// location, solved by the generic engine of csp/. docs/compilers.md describes the model, its
// orderings and where this implementation differs from the paper.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/compilers/csp_models/map_csp.hpp"

namespace termes {

// Variables: one per location, in row-major order. Value: the set of its outgoing directions as
// bits (1 << Direction); the edges to its other neighbours point in. Domain: locally_valid_choices
// (map_csp.hpp): every such set that satisfies, at that location alone, Property 2 (no inputs from both west and east or both
// north and south), the sink/source condition (fact 4 of docs/compilers.md: a traversable input unless it is the
// start, a traversable output unless it is an exit) and Property 5 (the start all out, an exit
// all in).
// Constraints:
//  * binary, for every pair of neighbours: they agree on the direction of their shared edge;
//  * no cycle (partial) and Properties 3 and 4 (global), shared with Edge-CSP (map_csp.hpp).
class LocationCspModel final : public MapCspModel {
 public:
  explicit LocationCspModel(const Structure& structure,
                            AcyclicityCheck acyclicity = AcyclicityCheck::cycle_check,
                            StopCondition* building_limits = nullptr);

  // The variable of a location.
  csp::Variable location_variable(Index location) const {
    return csp::Variable{variable_of_[location]};
  }
  Index location_of(csp::Variable x) const { return location_of_[x.index]; }

  std::size_t directed_edges(csp::Variable x, csp::Value v,
                             std::array<DirectedEdge, 4>& edges) const override;
  bool forbid_edge(csp::Pruner& pruner, Index from, Index to) const override;
  // The location's breadth-first distance from the start.
  std::uint64_t closeness_to_start(csp::Variable x) const override;
  std::string search_space() const override;

 private:
  std::vector<Index> location_of_;          // per variable
  std::vector<DirectionMask> present_;      // per variable: directions with a neighbour
  std::vector<std::uint32_t> variable_of_;  // per cell
};

// "location-csp" in the registry: complete.
std::unique_ptr<Compiler> make_location_csp_compiler();

}  // namespace termes
