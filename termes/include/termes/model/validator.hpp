// The ONE map validator of the project (docs/formats.md, "What a valid map is"). Every compiler's result and
// every test goes through it. Linear time and memory in the number of cells.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// The properties of a valid map, numbered as in docs/formats.md, "What a valid map is" (1-4 as in Sec. 3 of the
// paper; 0 and 5 make explicit what the paper assumes).
enum class Property : std::uint8_t {
  every_edge_directed = 0,  // each 4-adjacent pair has exactly one direction
  acyclic = 1,              // Property 1: no directed cycle
  no_opposing_inputs = 2,   // Property 2: no inputs from both W and E, or both N and S
  reaches_exit = 3,         // Property 3: every location reaches an exit along traversable edges
  reached_from_start = 4,   // Property 4: the start reaches every location along traversable edges
  start_and_exit_roles = 5  // the start has only outgoing, every exit only incoming edges
};
inline constexpr std::size_t property_count = 6;
const char* describe(Property p);

struct Violation {
  Property property;
  // The locations involved, the offending one first (for a cycle: the cycle in edge order).
  std::vector<Cell> locations;
  std::string message;  // readable, names further cells as (r,c); the first is given by lines()
};

struct ValidationOptions {
  // At most this many violations are listed per property; all are counted.
  std::size_t max_listed_per_property = 100;
};

struct ValidationReport {
  std::vector<Violation> violations;                   // the listed ones, by property
  std::array<std::uint64_t, property_count> counts{};  // all violations, per property
  bool valid() const;
  std::uint64_t total() const;
  // "property N at (r,c): message" for the first `limit` violations.
  std::vector<std::string> lines(std::size_t limit = ~std::size_t{0}) const;
  // One line: "valid map (L locations, E edges)" or "invalid map: K violations (...)".
  std::string summary() const;
};

// Checks every property. `structure` must be well formed (see structure_problem) and the map must
// have the structure's grid size.
ValidationReport validate_map(const Structure& structure, const Map& map,
                              const ValidationOptions& options = {});

}  // namespace termes
