// Breadth-first disassembly (Sec. 6, Alg. 1 of Deng, Hua, Napp, Petersen 2018): the one loop
// shared by bfd0, bfd and bfd-planar and by exact's greedy phases. The variants differ only in
// their connectivity test and frontier policy (the concepts below). The removal conditions
// (removal_state.hpp) and the frontier and retry semantics, precisely: docs/compilers.md,
// "Disassembly: the removal conditions" and "The frontier, precisely".
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bfd/removal_state.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes::bfd {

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
    const unsigned retried =
        options.retry == RetryPolicy::on_neighbour_removal ? around.unremoved : 0;
    for (unsigned d = 0; d < 4; ++d) {
      const Index w = around.neighbours[d];
      if (!(discovered & (1u << d)) &&
          !((retried & (1u << d)) && (candidate_state[w] & blocked_flag)))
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
  CompileResult result = disassembly_result(state, outcome, stop, [&connectivity, &state](Index v) {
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
