// What breadth-first disassembly (Sec. 6) knows while it removes locations: which are removed,
// in which order, the map so far, and the local conditions that block a candidate now
// (docs/compilers.md, "Disassembly: the removal conditions"). disassembly.hpp is the loop.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "termes/model/grid.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes::bfd {

using termes::GridNeighbours;

// What Alg. 1 needs to know about a candidate's surroundings, gathered once per try and shared
// by the local conditions, the connectivity test and the frontier update: the grid's
// neighbourhood and which neighbours are still there.
struct RemovalNeighbourhood : Neighbourhood {
  DirectionMask unremoved = 0;  // bit d: neighbour d is an unremoved location
  // Bit d: the traversable edge to neighbour d is still there (both ends unremoved).
  unsigned remaining_edges() const { return unremoved & traversable; }
  // Bit d: neighbour d is a removed location.
  unsigned removed() const { return present & ~unremoved & 0xFu; }
};

// The number of directions in a set of direction bits.
constexpr unsigned direction_count(unsigned bits) {
  return (bits & 1u) + ((bits >> 1) & 1u) + ((bits >> 2) & 1u) + ((bits >> 3) & 1u);
}

// Which locations are removed ("visited" in the paper), in which order, and the map so far:
// removing v directs its edges to the removed neighbours from v to them (fact 2 of docs/compilers.md: later to
// earlier), so once everything is removed the map is complete. Small on purpose: two bytes per
// cell (a flag byte and the map) and the order; a backtracking search undoes removals with
// restore_last().
class DisassemblyState {
 public:
  explicit DisassemblyState(const Structure& structure);

  const Structure& structure() const { return *structure_; }
  // Non-locations count as removed, so "unremoved" always means "an unremoved location".
  bool is_removed(Index i) const { return (cells_[i] & removed_bit) != 0; }
  bool is_unremoved_location(Index i) const { return (cells_[i] & removed_bit) == 0; }
  // The same as structure().is_exit(i), from the byte that the neighbour checks read anyway.
  bool is_exit(Index i) const { return (cells_[i] & exit_bit) != 0; }
  std::size_t remaining() const { return remaining_; }
  std::size_t removed_count() const { return order_.size(); }
  // The removal order so far; edges point from later to earlier entries.
  const std::vector<Index>& removal_order() const { return order_; }
  // The edges between removed locations, directed (the others are unset).
  const Map& map() const { return map_; }
  Map release_map() { return std::move(map_); }
  // The neighbouring locations of v by Direction (removed or not).
  std::array<Index, 4> neighbours(Index v) const { return neighbours_(v); }
  const GridNeighbours& grid() const { return neighbours_; }

  // Removes the unremoved location v (no condition is checked here).
  void remove(Index v);
  // The same, with v's neighbourhood as gathered before (saves looking at the neighbours again).
  void remove(const RemovalNeighbourhood& v);
  // Undoes the last removal (for backtracking searches).
  void restore_last();

 private:
  static constexpr std::uint8_t removed_bit = 1, exit_bit = 2;
  const Structure* structure_;
  GridNeighbours neighbours_;
  std::vector<std::uint8_t> cells_;  // per cell: removed_bit (or no location), exit_bit
  std::vector<Index> order_;
  Map map_;
  std::size_t remaining_ = 0;
};

// The reasons a location cannot be removed now, as bits (several may hold at once).
enum class Blocker : std::uint8_t {
  start_goes_last = 1,        // the start while other locations are left
  exit_beside_removed = 2,    // an exit with a removed neighbour (it would get an outgoing edge)
  no_traversable_step = 4,    // no traversable neighbour removed yet: no step to the visited part
  between_two_unvisited = 8,  // both W and E, or both N and S, neighbours unremoved (Property 2)
  would_disconnect = 16,      // the unremoved rest would fall apart (Property 4)
};
using BlockerSet = std::uint8_t;
constexpr BlockerSet bit(Blocker b) { return static_cast<BlockerSet>(b); }
constexpr bool has(BlockerSet set, Blocker b) { return (set & bit(b)) != 0; }
const char* describe(Blocker b);

// The neighbourhood of v now. Written out rather than built on termes::neighbourhood: this runs
// once per candidate in the hot loop of every BFD variant and of exact's greedy phases, and the
// grid layer's version reads the structure's role of v, one more array and cache line per
// candidate, where the start's index and the state's own byte answer the same (cachegrind, exact
// on random-buildable 316 x 316: 10% more first-level data misses in the whole run; see
// docs/results.md, "The redesign of the house").
inline RemovalNeighbourhood neighbourhood(const DisassemblyState& state, Index v) {
  const Structure& structure = state.structure();
  RemovalNeighbourhood n;
  n.location = v;
  n.neighbours = state.neighbours(v);
  n.is_start = v == structure.start();
  n.is_exit = state.is_exit(v);
  for (const Direction d : all_directions) {
    const Index w = n.neighbours[static_cast<unsigned>(d)];
    if (w == no_index) continue;
    n.present |= direction_bit(d);
    if (state.is_unremoved_location(w)) n.unremoved |= direction_bit(d);
    if (structure.traversable(v, w)) n.traversable |= direction_bit(d);
  }
  return n;
}

// All the local conditions (everything but connectivity) that block the candidate now; 0 if
// none. (Direction bits: north 1, east 2, south 4, west 8.)
inline BlockerSet local_blockers(const DisassemblyState& state, const RemovalNeighbourhood& n) {
  const unsigned removed = n.removed();
  BlockerSet blockers = 0;
  if (n.is_start && state.remaining() > 1) blockers |= bit(Blocker::start_goes_last);
  if (n.is_exit) {
    if (removed != 0) blockers |= bit(Blocker::exit_beside_removed);
  } else if ((removed & n.traversable) == 0) {
    blockers |= bit(Blocker::no_traversable_step);
  }
  if ((n.unremoved & 0b0101u) == 0b0101u || (n.unremoved & 0b1010u) == 0b1010u)
    blockers |= bit(Blocker::between_two_unvisited);
  return blockers;
}
inline BlockerSet local_blockers(const DisassemblyState& state, Index v) {
  return local_blockers(state, neighbourhood(state, v));
}

// One line for a stuck report: why v cannot be removed, naming the neighbours involved, e.g.
// "between two unvisited neighbours (north (0,1), south (2,1)); would disconnect the unvisited
// part".
std::string describe_blockers(const DisassemblyState& state, Index v, BlockerSet blockers);

}  // namespace termes::bfd
