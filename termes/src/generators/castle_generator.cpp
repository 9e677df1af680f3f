// The castle family: what designers draw when they draw a castle (the Napp group's castles, a
// hand-made castle with a moat): a keep of stepped terraces with a tower at each corner, a moat
// of holes around it crossed by a few bridges, rubble outside, the start and the exits on the
// border. As with terrain, nothing here decides whether a map exists: with no bridge the keep
// cannot be reached, with one the bridge is a cut vertex, with two or three it depends on where
// they are. docs/formats.md describes the construction.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "placement.hpp"
#include "termes/generators/generators.hpp"
#include "termes/model/random.hpp"

namespace termes {

namespace {

class CastleBuilder {
 public:
  explicit CastleBuilder(const GeneratorOptions& options)
      : n_(options.size),
        max_height_(options.max_height),
        random_(options.seed * 0xE7037ED1A0B428DBull + options.size * 0x8EBC6AF09C88C6E3ull +
                static_cast<std::uint64_t>(options.holes * 1e6) + 31 * options.exits +
                static_cast<std::uint64_t>(options.start) +
                (options.bridges ? 7 * (*options.bridges + 1) : 0)),
        s_(n_, n_),
        protected_(s_.cell_count(), 0) {}

  Structure build(const GeneratorOptions& options) {
    for (Index i = 0; i < s_.cell_count(); ++i) s_.set_height(i, 1);
    lay_out_keep_and_moat();
    raise_keep();
    raise_towers();
    dig_moat();
    build_bridges(options.bridges ? *options.bridges
                                  : static_cast<std::uint32_t>(random_.between(1, 3)));
    generators::place_border_roles(s_, options, random_, protected_);
    scatter_rubble(options.holes);
    return s_;
  }

 private:
  // The keep is the rectangle [top, bottom] x [left, right]; the moat the ring of width
  // moat_width around it; outside the moat at least two cells of ground to the border.
  void lay_out_keep_and_moat() {
    moat_width_ = static_cast<std::int64_t>(random_.between(1, 2));
    const auto n = static_cast<std::int64_t>(n_);
    const std::int64_t margin = std::max<std::int64_t>(2, n / 8);
    const std::int64_t slack = std::max<std::int64_t>(0, n / 10);
    top_ = margin + moat_width_ + static_cast<std::int64_t>(random_.between(0, slack));
    left_ = margin + moat_width_ + static_cast<std::int64_t>(random_.between(0, slack));
    bottom_ = n - 1 - margin - moat_width_ - static_cast<std::int64_t>(random_.between(0, slack));
    right_ = n - 1 - margin - moat_width_ - static_cast<std::int64_t>(random_.between(0, slack));
  }

  Index at(std::int64_t r, std::int64_t c) const {
    return s_.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c));
  }
  bool in_keep(std::int64_t r, std::int64_t c) const {
    return r >= top_ && r <= bottom_ && c >= left_ && c <= right_;
  }
  bool in_moat(std::int64_t r, std::int64_t c) const {
    return !in_keep(r, c) && r >= top_ - moat_width_ && r <= bottom_ + moat_width_ &&
           c >= left_ - moat_width_ && c <= right_ + moat_width_;
  }

  // Terraces rising one brick every `terrace` rings inward (Chebyshev distance from the keep's
  // edge), so every step between neighbours is at most one brick; leaves room for the towers.
  void raise_keep() {
    const auto terrace = static_cast<std::int64_t>(random_.between(1, 3));
    const auto highest = static_cast<std::int64_t>(std::max<Height>(1, max_height_ - 2));
    for (std::int64_t r = top_; r <= bottom_; ++r)
      for (std::int64_t c = left_; c <= right_; ++c) {
        const std::int64_t ring = std::min({r - top_, bottom_ - r, c - left_, right_ - c});
        s_.set_height(at(r, c), static_cast<Height>(std::min(highest, 1 + ring / terrace)));
      }
  }

  // A tower two or three cells inside each corner of the keep: a stepped pyramid up to four
  // bricks above the terrace it stands on (the maximum of profiles that change by one per step
  // changes by at most one too, so the towers can be climbed).
  void raise_towers() {
    const std::int64_t inset = std::min(bottom_ - top_, right_ - left_) >= 8 ? 3 : 2;
    for (const auto& [r0, c0] : {std::pair{top_ + inset, left_ + inset},
                                 {top_ + inset, right_ - inset},
                                 {bottom_ - inset, left_ + inset},
                                 {bottom_ - inset, right_ - inset}}) {
      const auto base = static_cast<std::int64_t>(s_.height(at(r0, c0)));
      const std::int64_t peak = std::min<std::int64_t>(
          max_height_, base + static_cast<std::int64_t>(random_.between(3, 4)));
      for (std::int64_t r = top_; r <= bottom_; ++r)
        for (std::int64_t c = left_; c <= right_; ++c) {
          // Capped by one brick per ring from the keep's edge, which stays at height 1 for the
          // bridges (the minimum of two profiles that change by one per step does too).
          const std::int64_t ring = std::min({r - top_, bottom_ - r, c - left_, right_ - c});
          const std::int64_t h = std::min(peak - std::abs(r - r0) - std::abs(c - c0), 1 + ring);
          if (h > static_cast<std::int64_t>(s_.height(at(r, c))))
            s_.set_height(at(r, c), static_cast<Height>(h));
        }
    }
  }

  void dig_moat() {
    for (std::int64_t r = top_ - moat_width_; r <= bottom_ + moat_width_; ++r)
      for (std::int64_t c = left_ - moat_width_; c <= right_ + moat_width_; ++c)
        if (in_moat(r, c)) s_.set_height(at(r, c), 0);
  }

  // Bridges straight across the moat at height 1 (the keep's outer ring and the ground outside
  // are at 1), on random sides at random places, corners included, apart from each other; their
  // ends and the cells beside the ends stay free of rubble. Where they land matters: the keep's
  // outer ring has straight sides, on which no location may receive from both neighbours
  // (Property 2), so without a bridge at one of its corners it must be a directed cycle, and
  // the castle has no map (docs/formats.md, "castle").
  void build_bridges(std::uint32_t count) {
    std::vector<std::pair<int, std::int64_t>> built;  // side, position
    for (std::uint32_t k = 0, attempts = 0; k < count && attempts < 1000; ++attempts) {
      const int side = static_cast<int>(random_.below(4));  // north, east, south, west
      const bool horizontal_side = side % 2 == 0;
      const std::int64_t low = horizontal_side ? left_ : top_;
      const std::int64_t high = horizontal_side ? right_ : bottom_;
      if (high < low) break;
      const std::int64_t position = static_cast<std::int64_t>(random_.between(low, high));
      const bool crowded = std::any_of(built.begin(), built.end(), [&](const auto& b) {
        return b.first == side && std::abs(b.second - position) < 2;
      });
      if (crowded) continue;
      built.emplace_back(side, position);
      ++k;
      for (std::int64_t step = 0; step <= moat_width_ + 1; ++step) {
        std::int64_t r = 0, c = 0;
        switch (side) {
          case 0:
            r = top_ - step, c = position;
            break;
          case 1:
            r = position, c = right_ + step;
            break;
          case 2:
            r = bottom_ + step, c = position;
            break;
          default:
            r = position, c = left_ - step;
            break;
        }
        if (step > 0) s_.set_height(at(r, c), 1);
        protect_with_neighbours(at(r, c));
      }
    }
  }

  void protect_with_neighbours(Index i) {
    protected_[i] = 1;
    for (const Direction d : all_directions)
      if (const Index j = s_.neighbour(i, d); j != no_index) protected_[j] = 1;
  }

  // Outside the moat: single-cell holes in the open (may_dig), and as many bricks added where a brick may go (no neighbour two below it), so
  // that piles of rubble grow; a fraction `density` of the outside cells each.
  void scatter_rubble(double density) {
    std::vector<Index> outside;
    for (std::int64_t r = 0; r < static_cast<std::int64_t>(n_); ++r)
      for (std::int64_t c = 0; c < static_cast<std::int64_t>(n_); ++c)
        if (!in_keep(r, c) && !in_moat(r, c) && !protected_[at(r, c)]) outside.push_back(at(r, c));
    if (outside.empty()) return;
    const auto target = static_cast<std::size_t>(density * static_cast<double>(outside.size()));
    for (std::size_t holes = 0, tries = 0; holes < target && tries < 20 * target + 50; ++tries) {
      const Index v = outside[random_.below(outside.size())];
      if (!s_.is_location(v) || !may_dig(v)) continue;
      s_.set_height(v, 0);
      ++holes;
    }
    for (std::size_t bricks = 0, tries = 0; bricks < target && tries < 20 * target + 50; ++tries) {
      const Index v = outside[random_.below(outside.size())];
      if (!s_.is_location(v)) continue;
      const Height h = s_.height(v) + 1;
      if (h > max_height_) continue;
      bool legal = true;
      for (const Direction d : all_directions)
        if (const Index u = s_.neighbour(v, d); u != no_index && s_.height(u) + 1 < h)
          legal = false;
      if (!legal) continue;
      s_.set_height(v, h);
      ++bricks;
    }
  }

  // A hole only in the open: all eight cells around it locations, so that holes stay apart from
  // each other, the moat and the border and never fence in a pocket.
  bool may_dig(Index v) const {
    const Cell c = s_.cell(v);
    for (std::int64_t dr = -1; dr <= 1; ++dr)
      for (std::int64_t dc = -1; dc <= 1; ++dc) {
        const std::int64_t r = c.row + dr, col = c.col + dc;
        if (!s_.in_grid(r, col) || (dr == 0 && dc == 0)) continue;
        if (!s_.is_location(at(r, col))) return false;
      }
    return c.row > 0 && c.col > 0 && c.row + 1 < n_ && c.col + 1 < n_;
  }

  std::uint32_t n_;
  Height max_height_;
  Random random_;
  Structure s_;
  std::vector<std::uint8_t> protected_;  // roles, bridges and their neighbours
  std::int64_t moat_width_ = 1, top_ = 0, left_ = 0, bottom_ = 0, right_ = 0;
};

}  // namespace

GeneratedStructure generate_castle(const GeneratorOptions& options) {
  if (options.size < minimum_size(Family::castle) || options.size > 65536)
    throw std::invalid_argument(
        fmt::format("the family castle needs --size between {} and 65536 (got {})",
                    minimum_size(Family::castle), options.size));
  if (options.max_height < 3 || options.max_height > max_height)
    throw std::invalid_argument(
        fmt::format("the family castle needs --max-height between 3 and {} (got {})", max_height,
                    options.max_height));
  if (!(options.holes >= 0 && options.holes <= 0.5))
    throw std::invalid_argument(
        fmt::format("--holes must be between 0 and 0.5 (got {})", options.holes));
  if (options.bridges && *options.bridges > 3)
    throw std::invalid_argument(
        fmt::format("--bridges must be between 0 and 3 (got {})", *options.bridges));
  const std::uint32_t most = most_exits(Family::castle, options.size, options.start);
  if (options.exits < 1 || options.exits > most)
    throw std::invalid_argument(
        fmt::format("--exits must be between 1 and {} for --size {} (got {})", most, options.size,
                    options.exits));
  return {CastleBuilder(options).build(options), std::nullopt, {}};
}

}  // namespace termes
