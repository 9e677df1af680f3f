// `sat`: the face encoding (termes/compilers/exact/map_sat_encoding.hpp) solved by the CDCL solver CaDiCaL. It
// is complete: a map, a proof that none exists, or "undecided" at a limit. Where the start or an
// exit lies on an inner face, cycles around it are cut lazily: the solver's model is checked by
// the validator and each cycle found becomes a clause, added between incremental solves. When no
// map exists and no certificate explains why, a core of locations whose conditions already
// conflict is extracted and shrunk (find_conflicting_locations). docs/compilers.md, "sat".
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

class MapSatEncoding;
class SatSolver;

// "sat" in the registry.
std::unique_ptr<Compiler> make_sat_compiler();

// The options (CompileOptions::parameters) of sat, also declared by exact:
//   phases    away-from-start (default): each edge first tried pointing from the end nearer the
//             start (breadth-first along traversable steps, minus the distance to the nearest
//             exit) to the other; hints: the caller's partial removal order where it says
//             something, away-from-start elsewhere; none: CaDiCaL's own (all true)
//   implied   switches (default): fact "at most k rising angles per face" (k exits); both-ways:
//             the same for falling angles too; none: only the faces' cycle clauses
//   cadical   comma-separated CaDiCaL options, e.g. elim=0,probe=0
//   explain-seconds  after proving "unbuildable", the seconds for shrinking the reason to a
//             small set of conflicting locations (default 10; 0: none)
const std::vector<CompilerOption>& sat_options();

// What another phase already knows, to steer the solver (never to restrict it).
struct SatHints {
  // Locations in the order a (partial) disassembly removed them, exits first: edges among them
  // are first tried pointing from the later to the earlier removed, edges from the rest into
  // them. Used with phases=hints.
  std::span<const Index> removal_order;
};

// The sat compiler's work for a callers that already started the clock (exact): limits from
// `options`, measured by `clock`.
CompileResult compile_with_face_encoding(const Structure& structure, const CompileOptions& options,
                                         StopCondition& clock, const SatHints& hints = {});

// A set of locations whose local conditions (Property 2, start and exit roles, a traversable
// way in and out) no acyclic orientation of the location graph satisfies together: a proof that
// no map exists that names the place.
struct ConflictingLocations {
  std::vector<Index> locations;  // increasing index order
  // Every location was shown necessary: without any one of them, an acyclic orientation
  // satisfies the conditions of the others.
  bool proved_minimal = false;
  std::uint64_t solver_calls = 0;
};

// Extracts an unsatisfiable core over per-location selectors (CaDiCaL's failed assumptions) and
// shrinks it by deletion, within `options`' limits. Nothing if the structure is buildable or the
// first core was not found in time; a set that may not be minimal if the shrinking was stopped.
std::optional<ConflictingLocations> find_conflicting_locations(const Structure& structure,
                                                               const CompileOptions& options);

// Whether some acyclic orientation of the location graph satisfies the local conditions of
// every location in `locations` (the other locations are unconstrained); std::nullopt at a
// limit. Checking a reported set, and the tests' independent check.
std::optional<bool> local_conditions_satisfiable(const Structure& structure,
                                                 std::span<const Index> locations,
                                                 const CompileOptions& options = {});

// The first directed cycle of a map whose local conditions hold (its locations in edge order),
// or nothing if the map is acyclic: what a lazy cycle cut excludes (MapSatEncoding::cycle_cut).
std::optional<std::vector<Index>> find_directed_cycle(const Structure& structure, const Map& map);

// "Away from the start": every edge's solver phase points up the potential d_start - d_exit
// (breadth-first distances along the structure's traversable steps), so that on level ground the
// first guess is already a valid map. Call after the encoding's clauses are written.
void set_away_from_start_phases(const Structure& structure, const MapSatEncoding& encoding,
                                SatSolver& solver);

// One line per reason: "these k locations cannot be ordered together: ...".
std::string describe(const Structure& structure, const ConflictingLocations& conflict);

}  // namespace termes
