#include "bfd/removal_state.hpp"

#include <fmt/format.h>

namespace termes::bfd {

DisassemblyState::DisassemblyState(const Structure& structure)
    : structure_(&structure),
      neighbours_(structure),
      cells_(structure.cell_count(), removed_bit),
      map_(structure),
      remaining_(structure.location_count()) {
  for (Index i = 0; i < structure.cell_count(); ++i)
    if (structure.is_location(i)) cells_[i] = structure.is_exit(i) ? exit_bit : 0;
  order_.reserve(structure.location_count());
}

void DisassemblyState::remove(Index v) { remove(neighbourhood(*this, v)); }

void DisassemblyState::remove(const RemovalNeighbourhood& v) {
  const unsigned removed_neighbours = v.removed();
  for (unsigned d = 0; d < 4; ++d)
    if (removed_neighbours & (1u << d)) map_.set_edge(v.location, v.neighbours[d]);
  cells_[v.location] |= removed_bit;
  order_.push_back(v.location);
  --remaining_;
}

void DisassemblyState::restore_last() {
  const Index v = order_.back();
  order_.pop_back();
  const RemovalNeighbourhood around = neighbourhood(*this, v);
  const unsigned removed_neighbours = around.removed();
  for (unsigned d = 0; d < 4; ++d)
    if (removed_neighbours & (1u << d)) map_.reset_edge(v, around.neighbours[d]);
  cells_[v] &= static_cast<std::uint8_t>(~removed_bit);
  ++remaining_;
}

const char* describe(Blocker b) {
  switch (b) {
    case Blocker::start_goes_last:
      return "the start goes last";
    case Blocker::exit_beside_removed:
      return "an exit must be removed before its neighbours";
    case Blocker::no_traversable_step:
      return "no traversable step to the visited part";
    case Blocker::between_two_unvisited:
      return "between two unvisited neighbours";
    case Blocker::would_disconnect:
      return "would disconnect the unvisited part";
  }
  return "?";
}

std::string describe_blockers(const DisassemblyState& state, Index v, BlockerSet blockers) {
  const Structure& s = state.structure();
  const auto at = [&](Direction d) { return format_cell(s, s.neighbour(v, d)); };
  const auto unremoved = [&](Direction d) {
    const Index n = s.neighbour(v, d);
    return n != no_index && state.is_unremoved_location(n);
  };
  std::string out;
  const auto add = [&out](const std::string& text) { out += (out.empty() ? "" : "; ") + text; };
  if (has(blockers, Blocker::start_goes_last))
    add(fmt::format("{} ({} other locations left)", describe(Blocker::start_goes_last),
                    state.remaining() - 1));
  if (has(blockers, Blocker::exit_beside_removed)) {
    std::string removed;
    for (const Direction d : all_directions)
      if (s.neighbour(v, d) != no_index && !unremoved(d))
        removed += fmt::format("{}{} {}", removed.empty() ? "" : ", ", to_string(d), at(d));
    add(fmt::format("{} (already removed: {})", describe(Blocker::exit_beside_removed), removed));
  }
  if (has(blockers, Blocker::no_traversable_step)) add(describe(Blocker::no_traversable_step));
  if (has(blockers, Blocker::between_two_unvisited)) {
    std::string pairs;
    for (const auto& [a, b] : {std::pair{Direction::north, Direction::south},
                               std::pair{Direction::west, Direction::east}})
      if (unremoved(a) && unremoved(b))
        pairs += fmt::format("{}{} {}, {} {}", pairs.empty() ? "" : "; ", to_string(a), at(a),
                             to_string(b), at(b));
    add(fmt::format("{} ({})", describe(Blocker::between_two_unvisited), pairs));
  }
  if (has(blockers, Blocker::would_disconnect)) add(describe(Blocker::would_disconnect));
  return out;
}

}  // namespace termes::bfd
