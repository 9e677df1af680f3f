// The structure model: a rectangular grid of cells, some of which are locations with a target
// height, one start and one or more exits (Sec. 2 of Deng, Hua, Napp, Petersen 2018).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace termes {

// A cell of the grid, addressed row-major: index = row * cols + col; (0,0) is the top-left.
using Index = std::uint32_t;
inline constexpr Index no_index = ~Index{0};

// Target height of a cell in bricks; 0 means "no location".
using Height = std::uint32_t;
inline constexpr Height max_height = 1'000'000;

struct Cell {
  std::uint32_t row = 0;
  std::uint32_t col = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// The four grid directions, clockwise from north. Opposites differ by 2.
enum class Direction : std::uint8_t { north = 0, east = 1, south = 2, west = 3 };
inline constexpr std::array<Direction, 4> all_directions{Direction::north, Direction::east,
                                                         Direction::south, Direction::west};
constexpr Direction opposite(Direction d) {
  return static_cast<Direction>((static_cast<unsigned>(d) + 2) & 3u);
}
const char* to_string(Direction d);

// What a location is for the robots. Stored in one byte per cell.
enum class Role : std::uint8_t { none = 0, start = 1, exit = 2 };

// Memory: 5 bytes per cell (a 32-bit height and a one-byte role), plus 4 bytes per exit, so a
// 4096 x 4096 grid takes about 84 MB.
class Structure {
 public:
  Structure() = default;
  // An empty grid (no locations) of the given size.
  Structure(std::uint32_t rows, std::uint32_t cols);

  std::uint32_t rows() const { return rows_; }
  std::uint32_t cols() const { return cols_; }
  std::size_t cell_count() const { return heights_.size(); }
  std::size_t location_count() const { return location_count_; }
  // Total bricks: the sum of all target heights.
  std::uint64_t brick_count() const;

  Index index(std::uint32_t row, std::uint32_t col) const { return row * cols_ + col; }
  Index index(Cell cell) const { return index(cell.row, cell.col); }
  Cell cell(Index i) const { return {i / cols_, i % cols_}; }
  bool in_grid(std::int64_t row, std::int64_t col) const {
    return row >= 0 && col >= 0 && row < rows_ && col < cols_;
  }

  Height height(Index i) const { return heights_[i]; }
  bool is_location(Index i) const { return heights_[i] != 0; }
  // Sets a target height (0 removes the location and its role).
  void set_height(Index i, Height h);
  std::span<const Height> heights() const { return heights_; }

  Role role(Index i) const { return static_cast<Role>(roles_[i]); }
  bool is_start(Index i) const { return role(i) == Role::start; }
  bool is_exit(Index i) const { return role(i) == Role::exit; }
  Index start() const { return start_; }
  // Exits in increasing index order.
  const std::vector<Index>& exits() const { return exits_; }
  // Marks the start (replacing any previous one). The cell must be a location.
  void set_start(Index i);
  void add_exit(Index i);
  void clear_exits();

  // The neighbouring location of i in direction d, or no_index if it is off the grid or is not a
  // location. i must be a cell of the grid.
  Index neighbour(Index i, Direction d) const {
    const std::uint32_t r = i / cols_, c = i % cols_;
    Index n = no_index;
    switch (d) {
      case Direction::north:
        n = r > 0 ? i - cols_ : no_index;
        break;
      case Direction::east:
        n = c + 1 < cols_ ? i + 1 : no_index;
        break;
      case Direction::south:
        n = r + 1 < rows_ ? i + cols_ : no_index;
        break;
      case Direction::west:
        n = c > 0 ? i - 1 : no_index;
        break;
    }
    return (n != no_index && heights_[n] != 0) ? n : no_index;
  }

  // True iff i has neighbouring locations on two opposite sides (west and east, or north and
  // south). Such a location cannot be an exit: it would receive from both sides (Property 2).
  bool between_two_neighbours(Index i) const {
    const auto present = [&](Direction d) { return neighbour(i, d) != no_index; };
    return (present(Direction::west) && present(Direction::east)) ||
           (present(Direction::north) && present(Direction::south));
  }

  // Robots can step between two neighbouring locations iff their heights differ by at most one.
  bool traversable(Index a, Index b) const {
    const Height ha = heights_[a], hb = heights_[b];
    return ha != 0 && hb != 0 && (ha > hb ? ha - hb : hb - ha) <= 1;
  }

  friend bool operator==(const Structure&, const Structure&) = default;

 private:
  std::uint32_t rows_ = 0;
  std::uint32_t cols_ = 0;
  std::vector<Height> heights_;
  std::vector<std::uint8_t> roles_;
  std::vector<Index> exits_;
  Index start_ = no_index;
  std::size_t location_count_ = 0;
};

// Why a structure is not well formed (no start, no exit, ...), or an empty string if it is.
// Compilers require a well-formed structure.
std::string structure_problem(const Structure& structure);

// "(r,c)" as used in every message of the project.
std::string format_cell(Cell cell);
std::string format_cell(const Structure& structure, Index i);

}  // namespace termes
