// The parts of breadth-first disassembly (Sec. 6, Alg. 1) that do not depend on the frontier
// policy or the connectivity test: the connectivity check before the start, the map of a
// removal order and the stuck report.
#include "bfd/disassembly.hpp"

#include <array>
#include <stdexcept>

#include <fmt/format.h>

#include "bfd/unremoved_graph.hpp"

#include <boost/pending/queue.hpp>

namespace termes::bfd {

std::vector<Index> unreachable_from_start(const DisassemblyState& state) {
  const Structure& s = state.structure();
  std::vector<Index> unreachable;
  if (s.start() == no_index || !state.is_unremoved_location(s.start())) return unreachable;
  // One breadth-first search (Boost.Graph). Not a BreadthFirstSearcher: it runs once, so a
  // deque (memory for the frontier only) replaces the recording queue, and nothing is reset.
  std::vector<std::uint8_t> colors(s.cell_count(), static_cast<std::uint8_t>(boost::white_color));
  boost::queue<Index> queue;
  std::size_t reached = 0;
  struct CountDiscoveries : boost::default_bfs_visitor {
    std::size_t* count;
    void discover_vertex(Index, const UnremovedTraversableGraph&) const { ++*count; }
  };
  boost::breadth_first_visit(unremoved_traversable_graph(state), s.start(), queue,
                             CountDiscoveries{{}, &reached}, ByteColorMap(colors.data()));
  if (reached == state.remaining()) return unreachable;
  for (Index i = 0; i < s.cell_count(); ++i)
    if (state.is_unremoved_location(i) && colors[i] == boost::white_color) unreachable.push_back(i);
  return unreachable;
}

Map map_from_removal_order(const Structure& structure, std::span<const Index> order) {
  if (order.size() != structure.location_count())
    throw std::invalid_argument(fmt::format(
        "map_from_removal_order: the order has {} entries, expected one per location ({})",
        order.size(), structure.location_count()));
  Map map(structure);
  const GridNeighbours neighbours(structure);
  std::vector<std::uint8_t> removed(structure.cell_count(), 0);
  for (const Index v : order) {
    for (const Index n : neighbours(v))
      if (n != no_index && removed[n]) map.set_edge(v, n);
    removed[v] = 1;
  }
  return map;
}

namespace detail {

std::vector<BlockedCandidate> blocked_candidates(const DisassemblyState& state,
                                                 std::span<const std::uint8_t> candidate_state) {
  std::vector<BlockedCandidate> blocked;
  for (Index i = 0; i < candidate_state.size(); ++i)
    if ((candidate_state[i] & blocked_flag) && state.is_unremoved_location(i))
      blocked.push_back({i, static_cast<BlockerSet>(candidate_state[i] & 0x1Fu)});
  return blocked;
}

}  // namespace detail

namespace {

std::vector<Index> unremoved_locations(const DisassemblyState& state) {
  std::vector<Index> left;
  left.reserve(state.remaining());
  for (Index i = 0; i < state.structure().cell_count(); ++i)
    if (state.is_unremoved_location(i)) left.push_back(i);
  return left;
}

constexpr const char* incomplete_note =
    "BFD is incomplete: getting stuck proves nothing about buildability (docs/compilers.md, "
    "docs/examples/developers.txt); a complete compiler decides.";

// At most this many frontier locations are described one by one.
constexpr std::size_t listed_frontier_limit = 100;

std::string describe_blocker_bits(BlockerSet blockers) {
  std::string out;
  for (unsigned b = 0; b < 5; ++b)
    if (blockers & (1u << b))
      out += fmt::format("{}{}", out.empty() ? "" : "; ", describe(static_cast<Blocker>(1u << b)));
  return out;
}

std::string stuck_reason(const DisassemblyState& state, const DisassemblyOutcome& outcome,
                         const std::function<bool(Index)>& keeps_connected) {
  const Structure& s = state.structure();
  std::array<std::size_t, 5> counts{};  // per Blocker bit
  std::size_t not_retried = 0;
  std::string lines;
  for (std::size_t k = 0; k < outcome.blocked_frontier.size(); ++k) {
    const auto [v, when_tried] = outcome.blocked_frontier[k];
    BlockerSet now = local_blockers(state, v);
    if (!s.is_start(v) && !keeps_connected(v)) now |= bit(Blocker::would_disconnect);
    for (unsigned b = 0; b < counts.size(); ++b) counts[b] += (now >> b) & 1u;
    not_retried += now == 0;
    if (k >= listed_frontier_limit) continue;
    lines += fmt::format("\n  {}: ", format_cell(s, v));
    if (now != 0)
      lines += describe_blockers(state, v, now);
    else
      lines += fmt::format(
          "removable now, but not tried again (when last tried: {}); a location returns to the "
          "queue only when a traversable neighbour of it is removed",
          describe_blocker_bits(when_tried));
  }
  if (outcome.blocked_frontier.size() > listed_frontier_limit)
    lines += fmt::format("\n  ... and {} more frontier locations",
                         outcome.blocked_frontier.size() - listed_frontier_limit);
  std::string tally;
  for (unsigned b = 0; b < counts.size(); ++b)
    if (counts[b] != 0)
      tally += fmt::format("{}{} {}", tally.empty() ? "" : ", ",
                           describe(static_cast<Blocker>(1u << b)), counts[b]);
  if (not_retried != 0)
    tally += fmt::format("{}removable now but not tried again {}", tally.empty() ? "" : ", ",
                         not_retried);
  return fmt::format(
      "breadth-first disassembly (Sec. 6, Alg. 1) is stuck after removing {} of {} locations: "
      "{} locations left (highlighted). The frontier ran empty; {} locations were tried and not "
      "removed (reasons now, a location may have several: {}).\n{}\nfrontier, in index order:{}",
      state.removed_count(), s.location_count(), state.remaining(), outcome.blocked_frontier.size(),
      tally, incomplete_note, lines);
}

std::string disconnected_reason(const DisassemblyState& state, const DisassemblyOutcome& outcome) {
  const Structure& s = state.structure();
  std::string examples;
  for (std::size_t k = 0; k < outcome.unreachable.size() && k < 10; ++k)
    examples += (k ? ", " : "") + format_cell(s, outcome.unreachable[k]);
  return fmt::format(
      "breadth-first disassembly (Sec. 6, Alg. 1) removed nothing: the traversable graph is not "
      "connected; {} of {} locations cannot be reached from the start {} (highlighted), e.g. {}{}. "
      "No valid map can exist (Property 4), but BFD only ever proves buildability, so it reports "
      "undecided.",
      outcome.unreachable.size(), s.location_count(), format_cell(s, s.start()), examples,
      outcome.unreachable.size() > 10 ? ", ..." : "");
}

}  // namespace

CompileResult disassembly_result(DisassemblyState& state, const DisassemblyOutcome& outcome,
                                 const StopCondition& stop,
                                 const std::function<bool(Index)>& keeps_connected) {
  CompileResult result;
  result.statistics.nodes = state.removed_count();
  result.statistics.failures = outcome.blocked_attempts;
  result.statistics.extra = {
      {"attempts", static_cast<double>(outcome.attempts)},
      {"blocked_attempts", static_cast<double>(outcome.blocked_attempts)},
      {"connectivity_checks", static_cast<double>(outcome.connectivity_checks)}};
  switch (outcome.end) {
    case DisassemblyEnd::complete:
      result.status = CompileStatus::map;
      result.map = state.release_map();
      break;
    case DisassemblyEnd::stuck:
      result.reason = stuck_reason(state, outcome, keeps_connected);
      result.highlighted = unremoved_locations(state);
      break;
    case DisassemblyEnd::disconnected:
      result.reason = disconnected_reason(state, outcome);
      result.highlighted = outcome.unreachable;
      break;
    case DisassemblyEnd::stopped:
      result.reason = fmt::format("{} after removing {} of {} locations", stop.reason(),
                                  state.removed_count(), state.structure().location_count());
      result.highlighted = unremoved_locations(state);
      break;
  }
  return result;
}

}  // namespace termes::bfd
