#include "termes/model/map.hpp"

#include <cassert>

namespace termes {

Map::Map(std::uint32_t rows, std::uint32_t cols)
    : rows_(rows), cols_(cols), bits_(static_cast<std::size_t>(rows) * cols, 0) {}

Map::Slot Map::slot_of(Index from, Index to) const {
  // The owner of an edge is its west or north endpoint; slot 0 is east, 1 is south.
  // Horizontal neighbours share a row (this matters when the grid has a single column).
  if (to == from + 1 && to % cols_ != 0) return {std::size_t{from} * 2, true};
  if (from == to + 1 && from % cols_ != 0) return {std::size_t{to} * 2, false};
  if (to == from + cols_) return {std::size_t{from} * 2 + 1, true};
  assert(from == to + cols_ && "set_edge/points need 4-adjacent cells");
  return {std::size_t{to} * 2 + 1, false};
}

void Map::store(Slot s, EdgeState state) {
  std::uint8_t& byte = bits_[s.slot >> 1];
  const unsigned shift = (s.slot & 1u) * 2;
  byte =
      static_cast<std::uint8_t>((byte & ~(3u << shift)) | (static_cast<unsigned>(state) << shift));
}

void Map::set_edge(Index from, Index to) {
  const Slot s = slot_of(from, to);
  const EdgeState wanted = s.from_is_owner ? EdgeState::forward : EdgeState::backward;
  const EdgeState now = state_of(s);
  store(s, now == EdgeState::unset || now == wanted ? wanted : EdgeState::conflicting);
}

void Map::reset_edge(Index a, Index b) { store(slot_of(a, b), EdgeState::unset); }

bool Map::points(Index from, Index to) const {
  const Slot s = slot_of(from, to);
  return state_of(s) == (s.from_is_owner ? EdgeState::forward : EdgeState::backward);
}

bool Map::is_directed(Index a, Index b) const {
  const EdgeState st = state_of(slot_of(a, b));
  return st == EdgeState::forward || st == EdgeState::backward;
}

bool Map::is_conflicting(Index a, Index b) const {
  return state_of(slot_of(a, b)) == EdgeState::conflicting;
}

double Map::probability(Index from, Index to) const {
  if (probabilities_.empty() || !points(from, to)) return 0.0;
  return probabilities_[slot_of(from, to).slot];
}

bool Map::has_probability(Index from, Index to) const {
  return !probabilities_.empty() && points(from, to) && probability_given_[slot_of(from, to).slot];
}

void Map::set_probability(Index from, Index to, double p) {
  if (probabilities_.empty()) {
    probabilities_.assign(bits_.size() * 2, 0.0);
    probability_given_.assign(bits_.size() * 2, false);
  }
  const std::size_t slot = slot_of(from, to).slot;
  probabilities_[slot] = p;
  probability_given_[slot] = true;
}

}  // namespace termes
