// Edge-CSP (Sec. 4): the map as a constraint satisfaction problem with one variable per pair of
// neighbouring locations, solved by the generic engine of csp/. docs/compilers.md describes the
// model, its orderings and where this implementation differs from the paper.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/compilers/csp_models/map_csp.hpp"

namespace termes {

// Variables: one per pair of 4-adjacent locations (a, b), a west or north of b, in row-major
// order of a (east edge before south edge), as for_each_adjacent_pair lists them. Values:
// `forward` (a -> b) or `backward` (b -> a). Edges at the start are fixed outward, edges at an
// exit inward.
// Constraints:
//  * Property 2 as binary constraints: at every location the two edges from opposite sides
//    (west/east, north/south) must not both point in; forward checking on them is the paper's
//    "row rule": once an edge points into a location, the opposite edge is forced outward;
//  * the sink/source condition (fact 4 of docs/compilers.md) as a partial constraint: a location other than the start
//    whose traversable edges all point out, or other than an exit whose traversable edges all
//    point in, is rejected as soon as the last of them is assigned;
//  * no cycle (partial) and Properties 3 and 4 (global), shared with Location-CSP (map_csp.hpp).
class EdgeCspModel final : public MapCspModel {
 public:
  static constexpr csp::Value forward = 0;   // from the west/north endpoint to the east/south one
  static constexpr csp::Value backward = 1;  // the reverse

  explicit EdgeCspModel(const Structure& structure,
                        AcyclicityCheck acyclicity = AcyclicityCheck::cycle_check,
                        StopCondition* building_limits = nullptr);

  std::size_t edge_count() const { return ends_.size(); }
  // The variable of the edge of `location` in direction d, or nothing if there is no neighbour.
  std::optional<csp::Variable> edge_variable(Index location, Direction d) const;
  // The value of an edge variable meaning "the edge points into `location`", for the edge of
  // `location` in direction d.
  static constexpr csp::Value incoming_value(Direction d) {
    return d == Direction::east || d == Direction::south ? backward : forward;
  }

  std::size_t directed_edges(csp::Variable x, csp::Value v,
                             std::array<DirectedEdge, 4>& edges) const override;
  bool forbid_edge(csp::Pruner& pruner, Index from, Index to) const override;
  // Sum of the two endpoints' breadth-first distances from the start.
  std::uint64_t closeness_to_start(csp::Variable x) const override;
  std::string search_space() const override;

 private:
  struct Ends {
    Index west_or_north;
    Index east_or_south;
  };
  static constexpr std::uint32_t no_variable = ~std::uint32_t{0};
  std::vector<Ends> ends_;                        // per variable
  std::vector<std::uint32_t> east_variable_of_;   // per cell: its east edge's variable
  std::vector<std::uint32_t> south_variable_of_;  // per cell: its south edge's variable
};

// "edge-csp" in the registry: complete.
std::unique_ptr<Compiler> make_edge_csp_compiler();

}  // namespace termes
