#include "placement.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/model/grid.hpp"
#include "termes/model/validator.hpp"

namespace termes::generators {

Cell border_cell(std::uint32_t n, std::uint32_t p) {
  const std::uint32_t side = n - 1;
  if (p < side) return {0, p};
  if (p < 2 * side) return {p - side, side};
  if (p < 3 * side) return {side, side - (p - 2 * side)};
  return {side - (p - 3 * side), 0};
}

std::vector<Index> corners(const Structure& s) {
  const std::uint32_t last_row = s.rows() - 1, last_col = s.cols() - 1;
  std::vector<Index> out;
  for (const Cell c : {Cell{0, 0}, Cell{0, last_col}, Cell{last_row, last_col}, Cell{last_row, 0}})
    if (std::find(out.begin(), out.end(), s.index(c)) == out.end()) out.push_back(s.index(c));
  return out;
}

namespace {

bool is_corner(const Structure& s, Index v) {
  const auto all = corners(s);
  return std::find(all.begin(), all.end(), v) != all.end();
}

bool on_border(const Structure& s, Index v) {
  const Cell c = s.cell(v);
  return c.row == 0 || c.col == 0 || c.row + 1 == s.rows() || c.col + 1 == s.cols();
}

// A random cell of the grid for which `accept` holds (the grid has one).
template <typename Accept>
Index random_cell(const Structure& s, Random& random, Accept&& accept) {
  for (;;) {
    const auto v = static_cast<Index>(random.below(s.cell_count()));
    if (accept(v)) return v;
  }
}

}  // namespace

void place_square_roles(Structure& s, const GeneratorOptions& options, Random& random) {
  const std::vector<Index> all = corners(s);
  // Four exits need a start that is not a corner.
  const bool avoid_corners = options.exits >= all.size();
  Index start = no_index;
  switch (options.start) {
    case StartPlacement::corner:
      start = all[random.below(all.size())];
      break;
    case StartPlacement::border:
      start = random_cell(s, random, [&](Index v) {
        return on_border(s, v) && !(avoid_corners && is_corner(s, v));
      });
      break;
    case StartPlacement::random:
      start = random_cell(s, random, [&](Index v) { return !(avoid_corners && is_corner(s, v)); });
      break;
  }
  std::vector<Index> free;
  for (const Index c : all)
    if (c != start) free.push_back(c);
  if (options.exits > free.size())
    throw std::invalid_argument(fmt::format(
        "--exits {}: a full square has exits only in its corners (any other cell lies between "
        "two locations, Property 2), and {} of them are free of the start",
        options.exits, free.size()));
  s.set_start(start);
  // With the start in a corner the first exit is the opposite one, as in Fig. 4.
  if (options.start == StartPlacement::corner) {
    const Cell c = s.cell(start);
    const Index opposite = s.index(s.rows() - 1 - c.row, s.cols() - 1 - c.col);
    std::swap(*std::find(free.begin(), free.end(), opposite), free.front());
  }
  for (std::size_t k = options.start == StartPlacement::corner ? 1 : 0; k < free.size(); ++k)
    std::swap(free[k], free[k + random.below(free.size() - k)]);
  for (std::uint32_t k = 0; k < options.exits; ++k) s.add_exit(free[k]);
}

}  // namespace termes::generators

namespace termes {
namespace {

// The map with row r's horizontal edges pointing away from column split_column[r] and column
// c's vertical edges away from row split_row[c].
Map map_of_splits(const Structure& s, const std::vector<std::uint32_t>& split_column,
                  const std::vector<std::uint32_t>& split_row) {
  Map map(s);
  const std::uint32_t n = s.rows();
  for (std::uint32_t r = 0; r < n; ++r)
    for (std::uint32_t c = 0; c < n; ++c) {
      const Index v = s.index(r, c);
      if (c + 1 < n) {
        const Index east = s.index(r, c + 1);
        c >= split_column[r] ? map.set_edge(v, east) : map.set_edge(east, v);
      }
      if (r + 1 < n) {
        const Index south = s.index(r + 1, c);
        r >= split_row[c] ? map.set_edge(v, south) : map.set_edge(south, v);
      }
    }
  return map;
}

}  // namespace

Map split_map(const Structure& s) {
  const std::uint32_t n = s.rows();
  if (n < 2 || s.cols() != n || s.location_count() != s.cell_count())
    throw std::invalid_argument("split_map: a full square of side at least 2 is needed");
  const Cell start = s.cell(s.start());
  const std::uint32_t last = n - 1;
  // Inner rows split at the start's column, inner columns at its row: on the inner lines the
  // map points away from the start as "distance from the start" would.
  std::vector<std::uint32_t> split_column(n, start.col), split_row(n, start.row);
  // Each border line may instead split at either end (all its edges point toward the other end)
  // or inside; the start's own lines keep its splits.
  const std::uint32_t inner_column = start.col > 0 && start.col < last ? start.col : n / 2;
  const std::uint32_t inner_row = start.row > 0 && start.row < last ? start.row : n / 2;
  const auto choices = [&](bool fixed, std::uint32_t own, std::uint32_t inner) {
    std::vector<std::uint32_t> out;
    if (fixed) return std::vector<std::uint32_t>{own};
    out = {0, last};
    if (n >= 3) out.push_back(inner);
    return out;
  };
  const auto top = choices(start.row == 0, start.col, inner_column);
  const auto bottom = choices(start.row == last, start.col, inner_column);
  const auto left = choices(start.col == 0, start.row, inner_row);
  const auto right = choices(start.col == last, start.row, inner_row);
  std::vector<std::uint8_t> wanted(s.cell_count(), 0);
  for (const Index e : s.exits()) wanted[e] = 1;
  for (const std::uint32_t t : top)
    for (const std::uint32_t b : bottom)
      for (const std::uint32_t l : left)
        for (const std::uint32_t r : right) {
          split_column[0] = t, split_column[last] = b, split_row[0] = l, split_row[last] = r;
          // Only corners can be sinks (every other location has a neighbour on a line through it
          // that its split sends it to); a corner is one iff both its edges point into it.
          bool exits_right = true;
          for (const Index corner : generators::corners(s)) {
            const Cell c = s.cell(corner);
            const bool horizontal_in = split_column[c.row] != c.col;
            const bool vertical_in = split_row[c.col] != c.row;
            if ((horizontal_in && vertical_in) != (wanted[corner] != 0)) exits_right = false;
          }
          // The sources are the cells where both lines through them split: the start alone.
          bool one_source = exits_right;
          for (std::uint32_t row = 0; row < n && one_source; ++row)
            if (split_row[split_column[row]] == row && s.index(row, split_column[row]) != s.start())
              one_source = false;
          if (!one_source) continue;
          Map map = map_of_splits(s, split_column, split_row);
          if (validate_map(s, map).valid()) return map;
        }
  throw std::logic_error(
      fmt::format("split_map: no valid map of splits for the {} x {} square", n, n));
}

}  // namespace termes

namespace termes::generators {

void place_border_roles(Structure& s, const GeneratorOptions& options, Random& random,
                        std::vector<std::uint8_t>& protect) {
  const std::uint32_t n = s.rows();
  const std::uint32_t perimeter = 4 * (n - 1);
  const auto protect_with_neighbours = [&](Index i) {
    protect[i] = 1;
    for (const Direction d : all_directions)
      if (const Index j = s.neighbour(i, d); j != no_index) protect[j] = 1;
  };
  // An exit at border position p; one between its two border neighbours gets a hole in the
  // next border cell clockwise.
  const auto add_exit = [&](std::uint32_t p) {
    const Index exit = s.index(border_cell(n, p));
    if (p % (n - 1) != 0) {
      const Index hole = s.index(border_cell(n, (p + 1) % perimeter));
      s.set_height(hole, 0);
      protect[hole] = 1;
    }
    s.add_exit(exit);
    protect_with_neighbours(exit);
  };
  if (options.start == StartPlacement::corner) {
    // Start (0,0), the first exit in the opposite corner, the others spread along the border
    // on both sides of it at equal spacing: 0, +step, -step, +2 step, -2 step, ...
    const std::uint32_t opposite = 2 * (n - 1);
    s.set_start(s.index(0, 0));
    protect_with_neighbours(s.start());
    const std::uint32_t step = perimeter / (options.exits + 1);
    for (std::uint32_t k = 0; k < options.exits; ++k) {
      const std::int64_t offset = static_cast<std::int64_t>((k + 1) / 2) * step * (k % 2 ? 1 : -1);
      add_exit(static_cast<std::uint32_t>(
          (static_cast<std::int64_t>(opposite) + offset + perimeter) % perimeter));
    }
    return;
  }
  const Index start =
      options.start == StartPlacement::border
          ? s.index(border_cell(n, static_cast<std::uint32_t>(random.below(perimeter))))
          : random_cell(s, random, [&](Index v) { return s.is_location(v); });
  s.set_start(start);
  protect_with_neighbours(start);
  // Exits at random border positions whose cell, notch and neighbours are free: at least two
  // steps from the start and from each other.
  for (std::uint32_t placed = 0, attempts = 0; placed < options.exits; ++attempts) {
    if (attempts > 64 * perimeter)
      throw std::invalid_argument(
          fmt::format("--exits {}: no room for that many exits on the border of a {} x {} grid "
                      "(they keep two cells from the start and from each other)",
                      options.exits, n, n));
    const auto p = static_cast<std::uint32_t>(random.below(perimeter));
    const Index exit = s.index(border_cell(n, p));
    const Index notch = s.index(border_cell(n, (p + 1) % perimeter));
    const bool needs_notch = p % (n - 1) != 0;
    if (protect[exit] || !s.is_location(exit) || (needs_notch && protect[notch])) continue;
    // The notch must leave every location beside it two neighbours (a corner beside it would
    // keep one: a dead end that no repair of the terrain may fill, since the notch stays).
    const auto keeps_two = [&](Index u) {
      if (u == no_index) return true;
      unsigned left = 0;
      for (const Direction d : all_directions)
        if (const Index w = s.neighbour(u, d); w != no_index && w != notch) ++left;
      return left >= 2;
    };
    if (needs_notch && !std::all_of(all_directions.begin(), all_directions.end(),
                                    [&](Direction d) { return keeps_two(s.neighbour(notch, d)); }))
      continue;
    add_exit(p);
    ++placed;
  }
}

}  // namespace termes::generators
