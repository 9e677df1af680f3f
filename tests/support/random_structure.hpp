// Test helper: random small structures (heights 1..3, optional holes, one to three exits).
#pragma once

#include <utility>
#include <vector>

#include "termes/model/random.hpp"
#include "termes/model/structure.hpp"

namespace termes::testing {

// Heights 1..3 on a rows x cols grid, holes with probability 1/hole_odds (0: none); returns the
// locations in index order.
inline std::vector<Index> draw_random_heights(Random& random, Structure& s,
                                              std::uint32_t hole_odds) {
  std::vector<Index> locations;
  for (Index i = 0; i < s.cell_count(); ++i) {
    if (hole_odds != 0 && random.below(hole_odds) == 0) continue;
    s.set_height(i, static_cast<Height>(random.between(1, 3)));
    locations.push_back(i);
  }
  return locations;
}

// A random structure on a rows x cols grid: heights 1..3, holes with probability 1/hole_odds
// (0: none), a random start and one or two random exits.
inline Structure random_structure(Random& random, std::uint32_t rows, std::uint32_t cols,
                                  std::uint32_t hole_odds) {
  while (true) {
    Structure s(rows, cols);
    const std::vector<Index> locations = draw_random_heights(random, s, hole_odds);
    if (locations.size() < 2) continue;
    const Index start = locations[random.below(locations.size())];
    s.set_start(start);
    const std::size_t exits = random.below(3) == 0 ? 2 : 1;
    for (std::size_t k = 0; k < exits; ++k) {
      const Index e = locations[random.below(locations.size())];
      if (e != start && !s.is_exit(e)) s.add_exit(e);
    }
    if (!s.exits().empty()) return s;
  }
}

// Like random_structure, but with two or three exits drawn among the locations that can be exits
// at all (not between two neighbours), so that most structures get past the exit checks and the
// several-exit cases of the compilers are exercised (random_structure's exits are mostly refused
// at once).
inline Structure random_structure_with_several_exits(Random& random, std::uint32_t rows,
                                                     std::uint32_t cols, std::uint32_t hole_odds) {
  while (true) {
    Structure s(rows, cols);
    const std::vector<Index> locations = draw_random_heights(random, s, hole_odds);
    if (locations.size() < 4) continue;
    const Index start = locations[random.below(locations.size())];
    s.set_start(start);
    std::vector<Index> candidates;
    for (const Index i : locations)
      if (i != start && !s.between_two_neighbours(i)) candidates.push_back(i);
    const std::size_t exits = 2 + random.below(2);
    if (candidates.size() < exits) continue;
    for (std::size_t k = 0; k < exits; ++k) {
      std::swap(candidates[k], candidates[k + random.below(candidates.size() - k)]);
      s.add_exit(candidates[k]);
    }
    return s;
  }
}

}  // namespace termes::testing
