// Repair: the buildable structure nearest to an unbuildable one, counted in changed locations
// (the wish that ends Deng, Hua, Napp, Petersen 2018: "compilers which can suggest modifications
// to make unbuildable structures buildable"). docs/compilers.md, "repair", gives the method and
// why it is sound and complete.
//
// The method extends the face encoding (termes/compilers/exact/map_sat_encoding.hpp). Heights matter to a map
// only through traversability: Property 2, the start and exit roles and acyclicity (the faces'
// cycle clauses) are about directions alone. So each changeable location gets a one-hot choice
// among its candidate heights, each edge a literal "traversable" implied by the two choices, and
// the local conditions "a traversable way in / out" are stated over those literals. The fewest
// changed locations are found with CaDiCaL under assumptions, core-guided by default (each
// unsatisfiable core of "these locations keep their heights" proves one more change necessary,
// and is relaxed by a totalizer, Bailleux and Boufkhad, CP 2003), or linearly (one totalizer
// over all locations, at most 0, 1, 2, ... changes). Either way the first satisfiable call is a
// repair with the minimum number of changes, and the unsatisfiable ones before it the proof.
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// Which way a change may move a height.
enum class HeightChangeDirection {
  raise,  // only higher than the target (add bricks)
  lower,  // only lower, never below one brick
  any,
};
const char* to_string(HeightChangeDirection direction);

// How the fewest changes are searched for; both are exact (docs/compilers.md, "repair").
enum class RepairSearch {
  // Unsatisfiable cores of "these locations keep their heights" each prove one more change
  // necessary and are relaxed one by one (OLL); independent defects are then proved one at a
  // time instead of all together.
  core_guided,
  // One counter over all locations, asked for at most 0, 1, 2, ... changes.
  linear,
};

struct RepairOptions {
  // Prove "no repair" once this many changes do not suffice; none: search until one is found
  // (or it is proved that no choice among the candidates repairs the structure).
  std::optional<std::size_t> max_changes;
  HeightChangeDirection direction = HeightChangeDirection::any;
  // A changed location's candidate heights: within max_step bricks of its target, and within one
  // brick of a neighbour's target (what a single change must reach to be traversable at all, so
  // that a lone spike or pit can be levelled however deep it is), as `direction` allows.
  unsigned max_step = 2;
  // Locations that keep their target height (besides the start and the exits, which always do).
  std::vector<Index> keep;
  // A change may also remove a location (height 0): every changeable location gets 0 as one
  // more candidate. The faces merged around removed locations are then kept acyclic by lazy
  // cycle cuts (docs/compilers.md, "repair").
  bool allow_remove = false;
  // A change may also turn a hole beside a location into a location (docs/compilers.md,
  // "repair"): such a hole gets the candidate heights within one brick of a neighbour's target,
  // and keeps 0 (staying a hole) as its target. Bridges a moat, joins an island. Not with
  // direction lower (it adds bricks).
  bool allow_add = false;
  // A repair in hand while the core-guided search proves its lower bound: after each new core,
  // the solver may spend this many conflicts on any repair that changes only locations met in
  // cores so far, then on making the best such repair smaller. It is written if the time limit
  // ends the search first (proved_fewest false), and the search stops once the lower bound
  // reaches it. 0: none (and nothing is written at the limit).
  std::uint64_t repair_in_hand_conflicts = 5000;
  RepairSearch search = RepairSearch::core_guided;
  // The implied face switch bounds of the encoding (on by default; a switch for measuring).
  bool face_switches = true;
  // Time limit, cancellation, progress and seed for the whole repair, the check by `checker`
  // included. Its compiler options (parameters) are not used. Progress phases: "encoding", then
  // "at least K changes needed; conflicts" (done: the solver's conflicts so far).
  CompileOptions limits;
};

struct HeightChange {
  Index location = no_index;
  Height from = 0;
  Height to = 0;
  friend bool operator==(const HeightChange&, const HeightChange&) = default;
};

enum class RepairStatus {
  // `structure` is buildable and differs from the input in `changes` only; the fewest changes
  // unless `proved_fewest` is false (the time limit ended the search first)
  repaired,
  none_within_limit,  // proved: no repair with at most max_changes changes among the candidates
  undecided,          // a limit was reached
};
const char* to_string(RepairStatus status);

struct RepairResult {
  RepairStatus status = RepairStatus::undecided;
  std::optional<Structure> structure;  // repaired: the input with `changes` applied
  std::optional<Map> map;              // repaired: a valid map of `structure`
  std::vector<HeightChange> changes;   // in increasing location order; empty if buildable as is
  // No repair with fewer changes exists (proved; with a proved repair equal to changes.size()).
  std::size_t lower_bound = 0;
  // repaired: whether no repair with fewer changes exists. False when the time limit stopped the
  // search with a repair in hand: then lower_bound < changes.size() is what was proved.
  bool proved_fewest = false;
  std::string reason;  // none_within_limit and undecided: why; repaired: how the map was checked
  CompileStatistics statistics;
};

// The candidate heights of cell v, its target first (only the target for the start, an exit and
// a kept location), and 0 last if it may be removed; for a hole beside a location with
// allow_add, 0 first and then the heights within one brick of a neighbour's target (none
// otherwise). `keep` is RepairOptions::keep as a per-cell mark (may be empty).
std::vector<Height> candidate_heights(const Structure& structure, Index v,
                                      const RepairOptions& options,
                                      const std::vector<std::uint8_t>& keep);

// Repairs a well-formed structure with the fewest changed locations. Every repaired structure is
// re-checked by `checker` (the registry's `exact`: it must find a map, within what is left of
// the time limit) and its map by the validator; a contradiction is a bug (std::logic_error).
// Throws std::invalid_argument for a malformed structure or a kept cell that is not a location.
// Never prints.
RepairResult repair_structure(const Structure& structure, const RepairOptions& options,
                              const Compiler& checker);

// The changed locations between two structures of the same grid, in increasing location order
// (a location appearing or disappearing counts too, with height 0 for "no location").
std::vector<HeightChange> height_changes(const Structure& original, const Structure& changed);

// "(r,c): 3 -> 2".
std::string describe(const Structure& structure, const HeightChange& change);
// For designers: "(r,c) from height 3 to 2", "(r,c) from a hole to height 1", "(r,c) from
// height 2 to a hole".
std::string describe_in_words(const Structure& structure, const HeightChange& change);

// What to change, for a designer told that a structure has no map: a repair found within
// `seconds` (heights and holes made locations), as one sentence with the command that makes
// it, e.g. "changing (12,30) from a hole to height 1 makes it buildable (the fewest changes):
// termes repair --allow-add". Nothing if no repair was found in time.
struct RepairSuggestion {
  RepairResult repair;
  std::string text;
};
std::optional<RepairSuggestion> suggest_repair(const Structure& structure, const Compiler& checker,
                                               double seconds,
                                               const std::atomic<bool>* cancel = nullptr);

}  // namespace termes
