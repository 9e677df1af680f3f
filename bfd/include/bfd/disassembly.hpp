// Breadth-first disassembly (Sec. 6, Alg. 1 of Deng, Hua, Napp, Petersen 2018): the one loop
// shared by bfd0, bfd and bfd-planar (and the pieces the exact compiler reuses).
//
// Disassembly reads the map backwards (fact 2 of docs/compilers.md, Sec. 6.1): locations are removed one by one,
// exits first and the start last, and every edge points from the later-removed to the
// earlier-removed endpoint. A location v may be removed when
//   - v is the start only if it is the last location left ("the start goes last");
//   - v is an exit only if none of its neighbours is removed yet (an exit has only incoming
//     edges, docs/formats.md, property 5);
//   - v is not an exit and has a traversable neighbour already removed (Property 3: v gets a
//     traversable outgoing edge towards the exits);
//   - v is not between two unremoved locations, west+east or north+south (Property 2: those
//     would both point into v; traversable or not, every edge counts; exits too);
//   - removing v leaves the unremoved locations traversably connected, with the start among
//     them (Property 4 for what is still to be removed).
// The variants differ only in how they answer the last question (ConnectivityTest below).
//
// Frontier semantics (identical for all variants, so they make identical decisions):
//   - The frontier starts with all exits, in increasing index order.
//   - Each step pops the frontier's next location v (FIFO for Alg. 1) and tests it.
//   - Removable: v is removed, and v's unremoved traversable neighbours that are not in the
//     frontier are pushed, in the order north, east, south, west ("discovered" from v).
//   - Not removable: what blocked v is recorded, and then, by the RetryPolicy,
//     * on_rediscovery (Alg. 1, the default): v leaves the frontier. It is tried again only when
//       it is discovered again, i.e. when another traversable neighbour of it is removed.
//     * after_every_removal: v is parked; after the next removal the parked locations go back to
//       the frontier in the order they failed, before the newly discovered ones. For a FIFO this
//       is "a location that cannot be removed now is put back at the end of the queue".
//     * on_neighbour_removal (used by `exact`): v is tried again when any neighbour of it is
//       removed, traversable or not; it then stops only where nothing at all is removable.
//   - Stuck: the frontier is empty while locations are left. With after_every_removal this means
//     a whole pass over the frontier removed nothing. With on_rediscovery a location may have
//     become removable after its last try (a non-traversable neighbour or a far-away part was
//     removed) without being tried again: that is how Alg. 1 gets stuck on the buildable
//     structures of fact 1 (docs/compilers.md) and docs/examples/developers.txt, which after_every_removal
//     disassembles.
//   - Before anything is removed the traversable graph of all locations must be connected
//     (Property 4). If it is not, disassembly stops at once ("disconnected"): no removal order
//     exists, and the connectivity tests assume a connected unremoved part.
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "termes/compilers/compiler.hpp"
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

// The neighbourhood of v now.
inline RemovalNeighbourhood neighbourhood(const DisassemblyState& state, Index v) {
  RemovalNeighbourhood n{termes::neighbourhood(state.grid(), v)};
  for_each_direction(n.present, [&](Direction d) {
    if (state.is_unremoved_location(n.neighbours[static_cast<unsigned>(d)]))
      n.unremoved |= direction_bit(d);
  });
  return n;
}

// All the local conditions (everything but connectivity) that block the candidate now; 0 if
// none. (Direction bits: north 1, east 2, south 4, west 8.)
inline BlockerSet local_blockers(const DisassemblyState& state, const RemovalNeighbourhood& n) {
  const Structure& s = state.structure();
  const unsigned removed = n.removed();
  BlockerSet blockers = 0;
  if (n.location == s.start() && state.remaining() > 1) blockers |= bit(Blocker::start_goes_last);
  if (state.is_exit(n.location)) {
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

// The connectivity test of Alg. 1: would removing a candidate leave the unremoved locations
// connected? Preconditions of keeps_connected(n): n.location is an unremoved location other than
// the start, and the unremoved locations are traversably connected (the loop keeps this
// invariant). The test is told of every removal through on_removed(n), after
// DisassemblyState::remove. unremoved_part_connected() answers, before the start, whether the
// invariant holds at all. A test is constructed from the state it watches and treats already
// removed locations as absent.
template <typename T>
concept ConnectivityTest = requires(T test, const T& const_test, const RemovalNeighbourhood& n,
                                    CompileStatistics& statistics) {
  { test.unremoved_part_connected() } -> std::same_as<bool>;
  { test.keeps_connected(n) } -> std::same_as<bool>;
  test.on_removed(n);
  const_test.add_statistics(statistics);  // appends its counters to statistics.extra
};

// The order in which candidates are tried. Alg. 1 uses FifoFrontier; a search may plug in another
// order (priorities, randomised ties) without touching the loop.
template <typename F>
concept FrontierPolicy = requires(F frontier, const F& const_frontier, Index v) {
  frontier.push(v);
  { frontier.pop() } -> std::same_as<Index>;
  { const_frontier.empty() } -> std::same_as<bool>;
};

// Sec. 6, Alg. 1: the queue of breadth-first disassembly. A ring buffer that doubles when full
// (std::deque would allocate a block every 128 entries); memory: the largest frontier.
class FifoFrontier {
 public:
  void push(Index v) {
    if (size_ == ring_.size()) grow();
    ring_[(head_ + size_) & (ring_.size() - 1)] = v;
    ++size_;
  }
  Index pop() {
    const Index v = ring_[head_];
    head_ = (head_ + 1) & (ring_.size() - 1);
    --size_;
    return v;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

 private:
  void grow() {
    std::vector<Index> bigger(ring_.empty() ? 64 : ring_.size() * 2);
    for (std::size_t k = 0; k < size_; ++k) bigger[k] = ring_[(head_ + k) & (ring_.size() - 1)];
    ring_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<Index> ring_;  // capacity: a power of two
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

// When a location that could not be removed is tried again (see the top of this file).
enum class RetryPolicy : std::uint8_t {
  on_rediscovery,       // Alg. 1: when another traversable neighbour of it is removed
  after_every_removal,  // put back at the end of the frontier: after every removal
  // When any neighbour of it, traversable or not, is removed. A blocked location can only become
  // removable then (Property 2 and the removed-step condition only change with a neighbour; a
  // cut vertex w stops being one only when a part it separates vanishes, whose last location is
  // a neighbour of w), so this stops exactly at dead ends, at O(1) cost per removal.
  on_neighbour_removal,
};

struct DisassemblyOptions {
  RetryPolicy retry = RetryPolicy::on_rediscovery;
};

enum class DisassemblyEnd {
  complete,      // every location removed: removal_order() is a valid removal order
  stuck,         // no candidate can be removed (BFD is incomplete: proves nothing)
  disconnected,  // the traversable graph is not connected: nothing was removed
  stopped,       // a time or node limit, or cancellation
};

// A location that was tried and could not be removed, and has not been removed since.
struct BlockedCandidate {
  Index location = no_index;
  // What blocked it when it was last tried: its local blockers if any, else would_disconnect
  // (connectivity is only asked when the local conditions hold).
  BlockerSet when_tried = 0;
};

struct DisassemblyOutcome {
  DisassemblyEnd end = DisassemblyEnd::stuck;
  // stuck: the locations tried and not removed, in increasing index order. (With
  // after_every_removal these are exactly the frontier of the last pass.)
  std::vector<BlockedCandidate> blocked_frontier;
  // disconnected: the locations the start does not reach, in increasing index order.
  std::vector<Index> unreachable;
  std::uint64_t attempts = 0;          // candidates tested
  std::uint64_t blocked_attempts = 0;  // of which could not be removed
  std::uint64_t connectivity_checks = 0;
};

// The locations not traversably reachable from the start (breadth-first, Boost.Graph), among the
// unremoved ones. Empty iff the unremoved locations are connected (and contain the start).
// Linear time; memory: a byte per cell and the search frontier.
std::vector<Index> unreachable_from_start(const DisassemblyState& state);

namespace detail {
// Per cell, during disassembly: in the frontier (or parked), tried and blocked, and the blockers
// of the last try in the low bits.
inline constexpr std::uint8_t queued_flag = 0x80;
inline constexpr std::uint8_t blocked_flag = 0x40;
std::vector<BlockedCandidate> blocked_candidates(const DisassemblyState& state,
                                                 std::span<const std::uint8_t> candidate_state);
}  // namespace detail

// Sec. 6, Alg. 1 with the frontier semantics described at the top of this file. Starts from
// `state` as given (normally nothing removed) and `frontier` empty. Reports progress as
// ("disassembly", removed, locations) and stops on `stop` (node count = removals).
template <FrontierPolicy Frontier, ConnectivityTest Connectivity>
DisassemblyOutcome disassemble(DisassemblyState& state, Frontier& frontier,
                               Connectivity& connectivity, StopCondition& stop,
                               const DisassemblyOptions& options = {}) {
  using detail::blocked_flag;
  using detail::queued_flag;
  const Structure& structure = state.structure();
  DisassemblyOutcome outcome;
  if (!connectivity.unremoved_part_connected()) {
    outcome.end = DisassemblyEnd::disconnected;
    outcome.unreachable = unreachable_from_start(state);
    return outcome;
  }
  const std::size_t total = structure.location_count();
  std::vector<std::uint8_t> candidate_state(structure.cell_count(), 0);
  std::vector<Index> parked;  // after_every_removal only
  const auto push = [&](Index v) {
    frontier.push(v);
    candidate_state[v] |= queued_flag;
  };
  for (const Index exit : structure.exits())
    if (state.is_unremoved_location(exit)) push(exit);

  while (state.remaining() > 0) {
    if (stop.should_stop(state.removed_count())) {
      outcome.end = DisassemblyEnd::stopped;
      return outcome;
    }
    // Looking at the clock costs about as much as a planar step: not at every attempt.
    if ((outcome.attempts & 63u) == 0) stop.report("disassembly", state.removed_count(), total);
    if (frontier.empty()) {
      outcome.end = DisassemblyEnd::stuck;
      outcome.blocked_frontier = detail::blocked_candidates(state, candidate_state);
      return outcome;
    }
    const Index v = frontier.pop();
    ++outcome.attempts;
    const RemovalNeighbourhood around = neighbourhood(state, v);
    BlockerSet blockers = local_blockers(state, around);
    // The start is only ever removable as the last location: nothing left to disconnect.
    if (blockers == 0 && v != structure.start()) {
      ++outcome.connectivity_checks;
      if (!connectivity.keeps_connected(around)) blockers = bit(Blocker::would_disconnect);
    }
    if (blockers != 0) {
      ++outcome.blocked_attempts;
      candidate_state[v] = static_cast<std::uint8_t>(blocked_flag | blockers);
      if (options.retry == RetryPolicy::after_every_removal)
        parked.push_back(v), candidate_state[v] |= queued_flag;
      continue;
    }
    state.remove(around);
    connectivity.on_removed(around);
    candidate_state[v] = 0;
    for (const Index p : parked) frontier.push(p);
    parked.clear();
    const unsigned discovered = around.remaining_edges();
    const unsigned retried = options.retry == RetryPolicy::on_neighbour_removal ? around.unremoved : 0;
    for (unsigned d = 0; d < 4; ++d) {
      const Index w = around.neighbours[d];
      if (!(discovered & (1u << d)) && !((retried & (1u << d)) && (candidate_state[w] & blocked_flag)))
        continue;
      if (!(candidate_state[w] & queued_flag)) push(w);
    }
  }
  outcome.end = DisassemblyEnd::complete;
  return outcome;
}

// Fact 2 of docs/compilers.md: the map of a complete removal order (every location exactly once): each edge
// points from the later-removed to the earlier-removed endpoint. (DisassemblyState::map() builds
// the same map as it goes.)
Map map_from_removal_order(const Structure& structure, std::span<const Index> order);

// The CompileResult of a disassembly: the map if complete; otherwise status undecided with the
// reason (the limit; or where and why it got stuck: for each blocked candidate what blocks it
// now, `keeps_connected` being asked once per candidate, or, if nothing does, what blocked it
// when it was last tried) and the locations left as `highlighted`.
CompileResult disassembly_result(DisassemblyState& state, const DisassemblyOutcome& outcome,
                                 const StopCondition& stop,
                                 const std::function<bool(Index)>& keeps_connected);

// A whole BFD compiler: Alg. 1 with the connectivity test C, which is constructed from the state
// (C(const DisassemblyState&)), and a frontier (FIFO for Alg. 1; exact's greedy phase passes
// another). `removal_order`, if given, receives the locations in the order they were removed (a
// prefix of a removal order when disassembly got stuck).
template <ConnectivityTest C, FrontierPolicy Frontier = FifoFrontier>
CompileResult compile_by_breadth_first_disassembly(const Structure& structure,
                                                   const CompileOptions& options,
                                                   const DisassemblyOptions& disassembly = {},
                                                   Frontier frontier = {},
                                                   std::vector<Index>* removal_order = nullptr) {
  StopCondition stop(options);
  DisassemblyState state(structure);
  C connectivity(state);
  const DisassemblyOutcome outcome = disassemble(state, frontier, connectivity, stop, disassembly);
  CompileResult result =
      disassembly_result(state, outcome, stop, [&connectivity, &state](Index v) {
        return connectivity.keeps_connected(neighbourhood(state, v));
      });
  connectivity.add_statistics(result.statistics);
  if (removal_order) *removal_order = state.removal_order();
  return result;
}

// The Compiler of the registry for one connectivity test: bfd0, bfd and bfd-planar differ only in C
// (and their names). Incomplete: never "unbuildable".
template <ConnectivityTest C>
class BreadthFirstDisassemblyCompiler final : public Compiler {
 public:
  BreadthFirstDisassemblyCompiler(std::string name, std::string description)
      : name_(std::move(name)), description_(std::move(description)) {}
  std::string name() const override { return name_; }
  std::string description() const override { return description_; }
  bool is_complete() const override { return false; }
  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    return compile_by_breadth_first_disassembly<C>(structure, options);
  }

 private:
  std::string name_, description_;
};

}  // namespace termes::bfd
