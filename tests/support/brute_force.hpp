// Test oracle: decides small structures by exhaustive search over assembly orders, written
// independently of every compiler. A valid map is the same thing as a linear order (start first)
// in which each location, when placed, has a traversable neighbour already placed (unless it is
// the start), has a traversable neighbour not yet placed (unless it is an exit; an exit comes
// after all its neighbours), and does not already have both west and east, or both north and
// south, neighbours placed (fact 3 of docs/compilers.md). Edges point from earlier to later. Memoised on the set of
// placed locations; fine for up to about 25 locations (at most 40).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes::testing {

class BruteForce {
 public:
  explicit BruteForce(const Structure& s) : s_(s), bit_of_(s.cell_count(), -1) {
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) bit_of_[i] = static_cast<int>(cells_.size()), cells_.push_back(i);
    if (cells_.size() > 40) throw std::invalid_argument("brute force: too many locations");
  }

  // A valid map, or nothing if none exists.
  std::optional<Map> solve() {
    order_.clear();
    failed_.clear();
    if (!extend(0)) return std::nullopt;
    Map map(s_);
    std::vector<std::size_t> position(s_.cell_count(), 0);
    for (std::size_t k = 0; k < order_.size(); ++k) position[order_[k]] = k;
    for_each_adjacent_pair(s_, [&](Index a, Index b) {
      position[a] < position[b] ? map.set_edge(a, b) : map.set_edge(b, a);
    });
    return map;
  }

 private:
  bool placed(std::uint64_t mask, Index i) const { return (mask >> bit_of_[i]) & 1u; }

  bool can_place(std::uint64_t mask, Index v) const {
    bool earlier = false, later = false, all_placed = true;
    for (const Direction d : all_directions) {
      const Index n = s_.neighbour(v, d);
      if (n == no_index) continue;
      const bool p = placed(mask, n);
      all_placed = all_placed && p;
      if (s_.traversable(v, n)) (p ? earlier : later) = true;
    }
    if (!s_.is_start(v) && !earlier) return false;
    if (s_.is_exit(v) ? !all_placed : !later) return false;
    const auto both = [&](Direction a, Direction b) {
      const Index x = s_.neighbour(v, a), y = s_.neighbour(v, b);
      return x != no_index && y != no_index && placed(mask, x) && placed(mask, y);
    };
    return !both(Direction::west, Direction::east) && !both(Direction::north, Direction::south);
  }

  bool extend(std::uint64_t mask) {
    if (order_.size() == cells_.size()) return true;
    if (failed_.count(mask)) return false;
    for (const Index v : cells_) {
      if (placed(mask, v) || (order_.empty() != s_.is_start(v))) continue;
      if (!can_place(mask, v)) continue;
      order_.push_back(v);
      if (extend(mask | (std::uint64_t{1} << bit_of_[v]))) return true;
      order_.pop_back();
    }
    failed_.insert(mask);
    return false;
  }

  const Structure& s_;
  std::vector<Index> cells_;
  std::vector<int> bit_of_;  // per cell: its bit in the placed mask
  std::vector<Index> order_;
  std::unordered_set<std::uint64_t> failed_;
};

inline std::optional<Map> brute_force_map(const Structure& s) { return BruteForce(s).solve(); }

}  // namespace termes::testing
