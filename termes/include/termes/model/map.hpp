// A map: one direction for every pair of 4-adjacent locations (Sec. 2, "the map"), and
// optionally the probability with which a robot takes each traversable edge (Sec. 8).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "termes/model/structure.hpp"

namespace termes {

// The state of one undirected grid edge, stored with its west or north endpoint.
// `forward` points east or south (away from the owning cell), `backward` west or north.
// `conflicting` records that both directions were given (a property 0 violation).
enum class EdgeState : std::uint8_t { unset = 0, forward = 1, backward = 2, conflicting = 3 };

// Memory: one byte per cell (two 2-bit edge states); 16 more bytes and 2 bits per cell once
// probabilities are attached.
class Map {
 public:
  Map() = default;
  Map(std::uint32_t rows, std::uint32_t cols);
  explicit Map(const Structure& structure) : Map(structure.rows(), structure.cols()) {}

  std::uint32_t rows() const { return rows_; }
  std::uint32_t cols() const { return cols_; }

  // The state of the edge between cell i and its east (south) neighbour cell.
  EdgeState east_state(Index i) const { return static_cast<EdgeState>(bits_[i] & 3u); }
  EdgeState south_state(Index i) const { return static_cast<EdgeState>((bits_[i] >> 2) & 3u); }

  // Directs the edge between the neighbouring cells `from` and `to` from `from` to `to`.
  // Directing an edge the other way than before marks it conflicting; `reset_edge` clears it.
  void set_edge(Index from, Index to);
  void reset_edge(Index a, Index b);
  // True iff the edge between neighbours a and b is directed from a to b (and not conflicting).
  bool points(Index from, Index to) const;
  // True iff the edge between neighbours a and b has exactly one direction.
  bool is_directed(Index a, Index b) const;
  // True iff both directions were given for the edge between neighbours a and b.
  bool is_conflicting(Index a, Index b) const;

  // The neighbour of i in direction d points at i / i points at it. The caller checks that the
  // neighbour exists.
  bool incoming(const Structure& s, Index i, Direction d) const {
    const Index n = s.neighbour(i, d);
    return n != no_index && points(n, i);
  }
  bool outgoing(const Structure& s, Index i, Direction d) const {
    const Index n = s.neighbour(i, d);
    return n != no_index && points(i, n);
  }

  // Transition probabilities (Sec. 8): for each directed traversable edge, the probability that a
  // robot at its tail takes it. Absent until set.
  bool has_probabilities() const { return !probabilities_.empty(); }
  // Probability of the edge from `from` to neighbour `to` (0 if unset or pointing the other way).
  double probability(Index from, Index to) const;
  // Whether a probability was set for the edge from `from` to neighbour `to` and the edge points
  // that way: a map file may leave some out (check_probabilities reports them as missing).
  bool has_probability(Index from, Index to) const;
  void set_probability(Index from, Index to, double p);
  void clear_probabilities() {
    probabilities_.clear();
    probability_given_.clear();
  }

  friend bool operator==(const Map&, const Map&) = default;

 private:
  // Index of the edge slot (2 per cell: 0 east, 1 south) and whether `from` is its owner.
  struct Slot {
    std::size_t slot;
    bool from_is_owner;
  };
  Slot slot_of(Index from, Index to) const;
  EdgeState state_of(Slot s) const {
    return static_cast<EdgeState>((bits_[s.slot >> 1] >> ((s.slot & 1u) * 2)) & 3u);
  }
  void store(Slot s, EdgeState state);

  std::uint32_t rows_ = 0;
  std::uint32_t cols_ = 0;
  std::vector<std::uint8_t> bits_;
  std::vector<double> probabilities_;    // 2 per cell, same slots as the edges
  std::vector<bool> probability_given_;  // the same slots: set by set_probability
};

// Calls f(a, b) once for every pair of 4-adjacent locations, a west of / north of b, in row-major
// order of a.
template <typename F>
void for_each_adjacent_pair(const Structure& s, F&& f) {
  const std::size_t n = s.cell_count();
  for (Index i = 0; i < n; ++i) {
    if (!s.is_location(i)) continue;
    if (const Index e = s.neighbour(i, Direction::east); e != no_index) f(i, e);
    if (const Index so = s.neighbour(i, Direction::south); so != no_index) f(i, so);
  }
}

}  // namespace termes
