// The grid layer; see termes/model/grid.hpp.
#include "termes/model/grid.hpp"

namespace termes {

Neighbourhood neighbourhood(const GridNeighbours& grid, Index location) {
  const Structure& structure = grid.structure();
  Neighbourhood result{location, grid(location)};
  result.is_start = structure.is_start(location);
  result.is_exit = structure.is_exit(location);
  for (const Direction d : all_directions) {
    const Index n = result.neighbours[static_cast<unsigned>(d)];
    if (n == no_index) continue;
    result.present |= direction_bit(d);
    if (structure.traversable(location, n)) result.traversable |= direction_bit(d);
  }
  return result;
}

}  // namespace termes
