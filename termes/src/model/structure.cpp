#include "termes/model/structure.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace termes {

const char* to_string(Direction d) {
  switch (d) {
    case Direction::north:
      return "north";
    case Direction::east:
      return "east";
    case Direction::south:
      return "south";
    case Direction::west:
      return "west";
  }
  return "?";
}

Structure::Structure(std::uint32_t rows, std::uint32_t cols)
    : rows_(rows),
      cols_(cols),
      heights_(static_cast<std::size_t>(rows) * cols, 0),
      roles_(static_cast<std::size_t>(rows) * cols, 0) {}

std::uint64_t Structure::brick_count() const {
  std::uint64_t total = 0;
  for (const Height h : heights_) total += h;
  return total;
}

void Structure::set_height(Index i, Height h) {
  if ((heights_[i] == 0) != (h == 0)) location_count_ += h != 0 ? 1 : -1;
  heights_[i] = h;
  if (h == 0) {
    if (is_start(i)) start_ = no_index;
    if (is_exit(i)) exits_.erase(std::find(exits_.begin(), exits_.end(), i));
    roles_[i] = 0;
  }
}

void Structure::set_start(Index i) {
  if (start_ != no_index) roles_[start_] = static_cast<std::uint8_t>(Role::none);
  if (is_exit(i)) exits_.erase(std::find(exits_.begin(), exits_.end(), i));
  start_ = i;
  roles_[i] = static_cast<std::uint8_t>(Role::start);
}

void Structure::add_exit(Index i) {
  if (is_exit(i)) return;
  if (is_start(i)) start_ = no_index;
  roles_[i] = static_cast<std::uint8_t>(Role::exit);
  exits_.insert(std::lower_bound(exits_.begin(), exits_.end(), i), i);
}

void Structure::clear_exits() {
  for (const Index e : exits_) roles_[e] = static_cast<std::uint8_t>(Role::none);
  exits_.clear();
}

std::string structure_problem(const Structure& s) {
  if (s.location_count() == 0) return "the structure has no locations";
  if (s.start() == no_index) return "the structure has no start";
  if (s.exits().empty()) return "the structure has no exit";
  return {};
}

std::string format_cell(Cell cell) { return fmt::format("({},{})", cell.row, cell.col); }
std::string format_cell(const Structure& s, Index i) { return format_cell(s.cell(i)); }

}  // namespace termes
