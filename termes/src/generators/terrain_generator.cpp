// The terrain family: the structures people draw, with towers, holes and cliffs. Unlike the
// families of Fig. 4, nothing here proves the result buildable or unbuildable; both occur, and
// deciding which is the compilers' job. docs/formats.md describes the construction.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "placement.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/generators/generators.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/random.hpp"

namespace termes {

namespace {

class TerrainBuilder {
 public:
  TerrainBuilder(const GeneratorOptions& options)
      : n_(options.size),
        max_height_(options.max_height),
        random_(options.seed * 0xA0761D6478BD642Full + options.size * 0x2545F4914F6CDD1Dull +
                static_cast<std::uint64_t>(options.holes * 1e6) + options.exits +
                // The placements other than the corner draw their own structures.
                0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(options.start)),
        s_(n_, n_),
        protected_(s_.cell_count(), 0) {}

  Structure build(const GeneratorOptions& options) {
    for (Index i = 0; i < s_.cell_count(); ++i) s_.set_height(i, 1);
    raise_towers();
    sprinkle_bricks();
    generators::place_border_roles(s_, options, random_, protected_);
    smooth_ = std::vector<Height>(s_.heights().begin(), s_.heights().end());
    carve_holes_and_cliffs(options.holes);
    repair();
    return s_;
  }

 private:
  // Towers and steps, each raised by legal brick increments: a peak of height t falls off by one
  // brick every `run` cells of Manhattan or Chebyshev distance (run 1 is a pyramid of steps,
  // longer runs are terraces). The pointwise maximum of such profiles, each changing by at most
  // one between neighbours, changes by at most one too, so every step stays traversable, and
  // the order in which robots would add the bricks level by level is legal.
  void raise_towers() {
    const std::size_t towers = std::max<std::size_t>(1, s_.cell_count() / 80);
    for (std::size_t k = 0; k < towers; ++k) {
      const auto row = static_cast<std::int64_t>(random_.below(n_));
      const auto col = static_cast<std::int64_t>(random_.below(n_));
      const auto top = static_cast<std::int64_t>(random_.between(2, max_height_));
      const auto run = static_cast<std::int64_t>(random_.between(1, 3));
      const bool square = random_.coin();
      const std::int64_t reach = (top - 1) * run;
      for (std::int64_t r = std::max<std::int64_t>(0, row - reach);
           r <= std::min<std::int64_t>(n_ - 1, row + reach); ++r)
        for (std::int64_t c = std::max<std::int64_t>(0, col - reach);
             c <= std::min<std::int64_t>(n_ - 1, col + reach); ++c) {
          const std::int64_t dr = std::abs(r - row), dc = std::abs(c - col);
          const std::int64_t distance = square ? std::max(dr, dc) : dr + dc;
          const std::int64_t h = top - distance / run;
          const Index i = s_.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c));
          if (h > static_cast<std::int64_t>(s_.height(i))) s_.set_height(i, static_cast<Height>(h));
        }
    }
  }

  // Single legal increments at random places: texture on the slopes.
  void sprinkle_bricks() {
    for (std::size_t k = 0; k < s_.cell_count() / 4; ++k) {
      const auto i = static_cast<Index>(random_.below(s_.cell_count()));
      const Height h = s_.height(i) + 1;
      if (h > max_height_) continue;
      bool legal = true;
      for (const Direction d : all_directions)
        if (const Index j = s_.neighbour(i, d); j != no_index && s_.height(j) + 1 < h)
          legal = false;
      if (legal) s_.set_height(i, h);
    }
  }

  // True iff location i (if it is one) has at least two traversable neighbours.
  bool well_connected(Index i) const {
    if (!s_.is_location(i)) return true;
    unsigned traversable = 0;
    for (const Direction d : all_directions)
      if (const Index j = s_.neighbour(i, d); j != no_index && s_.traversable(i, j)) ++traversable;
    return traversable >= 2;
  }
  bool region_well_connected(const std::vector<Index>& cells) const {
    for (const Index i : cells) {
      if (!well_connected(i)) return false;
      for (const Direction d : all_directions)
        if (const Index j = s_.neighbour(i, d); j != no_index && !well_connected(j)) return false;
    }
    return true;
  }

  // Applies new heights to `cells` (0: a hole) unless that leaves some location with fewer than
  // two traversable neighbours; returns whether it did.
  bool try_change(const std::vector<Index>& cells, const std::vector<Height>& heights) {
    std::vector<Height> before(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      before[k] = s_.height(cells[k]);
      s_.set_height(cells[k], heights[k]);
    }
    if (region_well_connected(cells)) return true;
    for (std::size_t k = cells.size(); k-- > 0;) s_.set_height(cells[k], before[k]);
    return false;
  }

  // A change: new heights (0: a hole) for some cells.
  struct Change {
    std::vector<Index> cells;
    std::vector<Height> heights;
  };

  // Holes (random blobs of 1 to 4 cells) and cliffs (blocks moved up or down by two or three
  // bricks, see cliff), half of the changed cells each, until a fraction `density` of the cells
  // has changed (or many tries in a row were refused).
  void carve_holes_and_cliffs(double density) {
    const auto target = static_cast<std::size_t>(density * static_cast<double>(s_.cell_count()));
    std::size_t changed_holes = 0, changed_cliffs = 0, refused = 0;
    while (changed_holes + changed_cliffs < target && refused < 50 + 20 * target) {
      const bool hole = changed_holes <= changed_cliffs;
      const Change change = hole ? hole_blob() : cliff();
      if (!change.cells.empty() && try_change(change.cells, change.heights))
        (hole ? changed_holes : changed_cliffs) += change.cells.size();
      else
        ++refused;
    }
  }

  bool changeable(Index i) const {
    const Cell c = s_.cell(i);
    const bool border = c.row == 0 || c.col == 0 || c.row + 1 == n_ || c.col + 1 == n_;
    return !protected_[i] && !border && s_.is_location(i);
  }

  Change hole_blob() {
    std::vector<Index> blob{static_cast<Index>(random_.below(s_.cell_count()))};
    if (!changeable(blob[0])) return {};
    const auto size = random_.between(1, 4);
    while (static_cast<std::int64_t>(blob.size()) < size) {
      const Index from = blob[random_.below(blob.size())];
      const Index next = s_.neighbour(from, all_directions[random_.below(4)]);
      if (next == no_index || !changeable(next)) break;
      if (std::find(blob.begin(), blob.end(), next) == blob.end()) blob.push_back(next);
    }
    return {blob, std::vector<Height>(blob.size(), 0)};
  }

  // A block of 2 x 2 to 5 x 5 cells moved up or down by `jump` (2 or 3) bricks, with ramps:
  // the jump - 1 strips of cells beyond a side move by jump - 1, ..., 1, so that on level ground
  // the block stays reachable over the ramp. Mostly (7 in 8) a pass with ramps on two opposite
  // sides, otherwise a bay with one ramp; the other sides (and the ramps' sides) are cliffs.
  // Bays are what makes most terrain unbuildable: robots must enter and leave them on the same
  // side, which Property 2 often forbids.
  Change cliff() {
    const auto rows = static_cast<std::int64_t>(random_.between(2, 5));
    const auto cols = static_cast<std::int64_t>(random_.between(2, 5));
    const auto jump = static_cast<std::int64_t>(random_.between(2, 3));
    std::int64_t sign = random_.coin() ? 1 : -1;
    const Direction ramp = all_directions[random_.below(4)];
    const bool pass = random_.below(8) != 0;
    const auto n = static_cast<std::int64_t>(n_);
    const std::int64_t top = static_cast<std::int64_t>(random_.below(n_)) - rows / 2;
    const std::int64_t left = static_cast<std::int64_t>(random_.below(n_)) - cols / 2;
    // The block and its ramps are placed whole or not at all: a ramp cut off by the border or a
    // protected cell would turn a pass into a bay.
    Change change;
    bool whole = true;
    const auto move = [&](std::int64_t r, std::int64_t c, std::int64_t by) {
      const bool inside = r >= 0 && c >= 0 && r < n && c < n;
      const Index i = inside
                          ? s_.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c))
                          : no_index;
      if (!inside || !changeable(i)) {
        whole = false;
        return;
      }
      change.cells.push_back(i);
      change.heights.push_back(static_cast<Height>(std::clamp<std::int64_t>(
          static_cast<std::int64_t>(s_.height(i)) + sign * by, 1, max_height_)));
    };
    const auto add_ramp = [&](Direction side) {
      for (std::int64_t k = 1; k < jump; ++k) {
        const std::int64_t by = jump - k;
        switch (side) {
          case Direction::north:
            for (std::int64_t c = left; c < left + cols; ++c) move(top - k, c, by);
            break;
          case Direction::south:
            for (std::int64_t c = left; c < left + cols; ++c) move(top + rows - 1 + k, c, by);
            break;
          case Direction::west:
            for (std::int64_t r = top; r < top + rows; ++r) move(r, left - k, by);
            break;
          case Direction::east:
            for (std::int64_t r = top; r < top + rows; ++r) move(r, left + cols - 1 + k, by);
            break;
        }
      }
    };
    // Move the way there is room for (heights stay in 1..max_height, and a clamped block would
    // lose its ramps).
    Height low = max_height_, high = 1;
    for (std::int64_t r = std::max<std::int64_t>(0, top); r < std::min(n, top + rows); ++r)
      for (std::int64_t c = std::max<std::int64_t>(0, left); c < std::min(n, left + cols); ++c) {
        const Height h =
            s_.height(s_.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c)));
        if (h != 0) low = std::min(low, h), high = std::max(high, h);
      }
    const bool room_up = high + jump <= max_height_, room_down = low > jump;
    if (!room_up && !room_down) return {};
    if (sign > 0 ? !room_up : !room_down) sign = -sign;
    for (std::int64_t r = top; r < top + rows; ++r)
      for (std::int64_t c = left; c < left + cols; ++c) move(r, c, jump);
    add_ramp(ramp);
    if (pass) add_ramp(opposite(ramp));
    if (!whole) return {};
    return change;
  }

  // Changes can still cut parts off from the start (a ring of cliffs or holes), leave a location
  // with fewer than two traversable neighbours once such a cut is mended, or make a cut vertex
  // of the traversable graph (plus an edge from the start to the exits): a pocket that the
  // certificates of termes/compilers/exact/certificates.hpp would see at once. Restore the smooth heights of the
  // changed cells around each such location (within `radius`, doubled whenever a round restores
  // nothing), until none is left. The smooth terrain has none of these faults, so this ends.
  void repair() {
    std::uint32_t radius = 1;
    for (;;) {
      std::vector<Index> broken = unreachable_from_start();
      if (broken.empty())
        for (Index i = 0; i < s_.cell_count(); ++i)
          if (!well_connected(i)) broken.push_back(i);
      if (broken.empty()) broken = bipolar_cut_locations(s_);
      if (broken.empty()) return;
      bool restored = false;
      for (const Index i : broken) restored |= restore_around(i, radius);
      // Restoring the whole grid leaves only what the start, the exits and the holes beside them
      // make: on a small grid they can leave a location with a single neighbour for good.
      if (!restored && radius > 2 * n_)
        throw std::invalid_argument(fmt::format(
            "--exits {}: the {} x {} terrain has no room for that many exits where exits can be",
            s_.exits().size(), n_, n_));
      radius = restored ? 1 : 2 * radius;
    }
  }

  // Restores the smooth height of every changed cell within Chebyshev distance `radius` of i.
  bool restore_around(Index i, std::uint32_t radius) {
    const Cell centre = s_.cell(i);
    bool restored = false;
    const std::uint32_t top = centre.row > radius ? centre.row - radius : 0;
    const std::uint32_t left = centre.col > radius ? centre.col - radius : 0;
    for (std::uint32_t r = top; r <= std::min(n_ - 1, centre.row + radius); ++r)
      for (std::uint32_t c = left; c <= std::min(n_ - 1, centre.col + radius); ++c) {
        const Index j = s_.index(r, c);
        if (s_.height(j) != smooth_[j]) {
          s_.set_height(j, smooth_[j]);
          restored = true;
        }
      }
    return restored;
  }

  std::vector<Index> unreachable_from_start() const {
    const std::vector<std::uint8_t> seen = reachable_from(traversable_graph(s_), s_.start());
    std::vector<Index> unreachable;
    for (Index i = 0; i < s_.cell_count(); ++i)
      if (s_.is_location(i) && !seen[i]) unreachable.push_back(i);
    return unreachable;
  }

  std::uint32_t n_;
  Height max_height_;
  Random random_;
  Structure s_;
  std::vector<std::uint8_t> protected_;  // start, exits, their neighbours, holes beside exits
  std::vector<Height> smooth_;           // the heights before holes and cliffs
};

}  // namespace

GeneratedStructure generate_terrain(const GeneratorOptions& options) {
  if (options.size < minimum_size(Family::terrain) || options.size > 65536)
    throw std::invalid_argument(
        fmt::format("the family terrain needs --size between {} and 65536 (got {})",
                    minimum_size(Family::terrain), options.size));
  if (options.max_height < 3 || options.max_height > max_height)
    throw std::invalid_argument(
        fmt::format("the family terrain needs --max-height between 3 and {} (got {})", max_height,
                    options.max_height));
  if (!(options.holes >= 0 && options.holes <= 0.5))
    throw std::invalid_argument(
        fmt::format("--holes must be between 0 and 0.5 (got {})", options.holes));
  const std::uint32_t most = most_exits(Family::terrain, options.size, options.start);
  if (options.exits < 1 || options.exits > most)
    throw std::invalid_argument(
        fmt::format("--exits must be between 1 and {} for --size {} (got {})", most, options.size,
                    options.exits));
  return {TerrainBuilder(options).build(options), std::nullopt, {}};
}

}  // namespace termes
