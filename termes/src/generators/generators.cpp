#include "termes/generators/generators.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "placement.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/random.hpp"
#include "termes/model/validator.hpp"

namespace termes {

const char* to_string(Family f) {
  switch (f) {
    case Family::flat:
      return "flat";
    case Family::random_buildable:
      return "random-buildable";
    case Family::random_unbuildable:
      return "random-unbuildable";
    case Family::rafts:
      return "rafts";
    case Family::terrain:
      return "terrain";
    case Family::castle:
      return "castle";
  }
  return "?";
}

const char* to_string(StartPlacement placement) {
  switch (placement) {
    case StartPlacement::corner:
      return "corner";
    case StartPlacement::border:
      return "border";
    case StartPlacement::random:
      return "random";
  }
  return "?";
}

std::optional<StartPlacement> start_placement_from_string(std::string_view name) {
  for (const StartPlacement p :
       {StartPlacement::corner, StartPlacement::border, StartPlacement::random})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

std::optional<Family> family_from_string(std::string_view name) {
  for (const Family f : all_families)
    if (name == to_string(f)) return f;
  return std::nullopt;
}

std::uint32_t minimum_size(Family f) {
  switch (f) {
    case Family::flat:
      return 2;
    case Family::random_buildable:
      return 2;
    case Family::random_unbuildable:
      return 5;
    case Family::rafts:
      return 5;
    case Family::terrain:
      return 4;
    case Family::castle:
      return 12;
  }
  return 2;
}

namespace {
// Rafts on a t x t lattice (see rafts below): the number of lattice rows and columns for side n.
std::int64_t raft_lattice(std::int64_t n) { return std::max<std::int64_t>(1, (n - 7) / 5 + 1); }
// Whether the boustrophedon through the raft lattice starts at the top-left raft (it ends at the
// bottom-right one), so that the ramp lies above the top-left raft.
bool rafts_ramp_top_left(std::int64_t t) { return (t - 1) % 2 == 0; }
}  // namespace

std::uint32_t most_exits(Family f, std::uint32_t n, StartPlacement start) {
  switch (f) {
    case Family::flat:
    case Family::random_buildable:
    case Family::random_unbuildable:
      // The corners; all four only if the start need not be one.
      return n >= 3 && start != StartPlacement::corner ? 4 : 3;
    case Family::rafts: {
      // The bottom-right raft reaches its corner; so can the bottom-left one and, when the ramp
      // is not above it, the top-right one.
      const std::int64_t t = raft_lattice(n);
      return t < 2 ? 1 : rafts_ramp_top_left(t) ? 3 : 2;
    }
    case Family::terrain:
    case Family::castle:
      return std::max<std::uint32_t>(1, n - 2);
  }
  return 1;
}

namespace {

// The map with every edge pointing east or south: valid for an n x n grid with the start at the
// top-left and the exit at the bottom-right whenever every location but the start has a
// traversable west or north neighbour and every location but the exit a traversable east or south
// neighbour (acyclic, inputs only from west and north; Properties 3 and 4 then follow, fact 4 of docs/compilers.md).
Map east_south_map(const Structure& s) {
  Map map(s);
  for_each_adjacent_pair(s, [&](Index a, Index b) { map.set_edge(a, b); });
  return map;
}

Structure square(std::uint32_t n, Height height) {
  Structure s(n, n);
  for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, height);
  s.set_start(s.index(0, 0));
  s.add_exit(s.index(n - 1, n - 1));
  return s;
}

// One of the 8 symmetries of the square, applied to structure and map alike, so that start and
// exit sit at a random pair of opposite corners.
class SquareSymmetry {
 public:
  SquareSymmetry(std::uint32_t n, unsigned which) : n_(n), which_(which & 7u) {}
  Index apply(const Structure& s, Index i) const {
    Cell c = s.cell(i);
    if (which_ & 4u) std::swap(c.row, c.col);
    if (which_ & 1u) c.row = n_ - 1 - c.row;
    if (which_ & 2u) c.col = n_ - 1 - c.col;
    return s.index(c);
  }
  Structure apply(const Structure& s) const {
    Structure out(s.rows(), s.cols());
    for (Index i = 0; i < s.cell_count(); ++i) out.set_height(apply(s, i), s.height(i));
    out.set_start(apply(s, s.start()));
    for (const Index e : s.exits()) out.add_exit(apply(s, e));
    return out;
  }
  Map apply(const Structure& s, const Map& map) const {
    Map out(s.rows(), s.cols());
    for_each_adjacent_pair(s, [&](Index a, Index b) {
      if (map.points(a, b)) out.set_edge(apply(s, a), apply(s, b));
      if (map.points(b, a)) out.set_edge(apply(s, b), apply(s, a));
    });
    return out;
  }

 private:
  std::uint32_t n_;
  unsigned which_;
};

// Undirected "links": grid edges whose endpoints must end up traversable.
struct Links {
  std::vector<std::uint8_t> east, south;  // per cell
  bool linked(const Structure& s, Index a, Index b) const {
    const Index first = std::min(a, b);
    return s.cell(a).row == s.cell(b).row ? east[first] : south[first];
  }
};

// Links that make the east/south map valid (see east_south_map): each location but the start
// links to its west or north neighbour (a random in-tree rooted at the start); each location but
// the exit that no later neighbour linked to gets one more link east or south.
Links choose_links(const Structure& s, Random& random) {
  const std::uint32_t n = s.rows();
  Links links{std::vector<std::uint8_t>(s.cell_count(), 0),
              std::vector<std::uint8_t>(s.cell_count(), 0)};
  std::vector<std::uint8_t> has_forward(s.cell_count(), 0);
  for (std::uint32_t r = 0; r < n; ++r)
    for (std::uint32_t c = 0; c < n; ++c) {
      if (r == 0 && c == 0) continue;
      const bool west = c > 0 && (r == 0 || random.coin());
      const Index parent = west ? s.index(r, c - 1) : s.index(r - 1, c);
      (west ? links.east : links.south)[parent] = 1;
      has_forward[parent] = 1;
    }
  for (std::uint32_t r = 0; r < n; ++r)
    for (std::uint32_t c = 0; c < n; ++c) {
      const Index i = s.index(r, c);
      if (has_forward[i] || (r == n - 1 && c == n - 1)) continue;
      const bool east = c + 1 < n && (r + 1 == n || random.coin());
      (east ? links.east : links.south)[i] = 1;
    }
  return links;
}

// The largest function below `bound` (if lower) or the smallest above it (if !lower) that changes
// by at most 1 along every link: a multi-source breadth-first search with one bucket per height
// (Dial's algorithm). Such envelopes of sparse random seeds give valleys and hills.
std::vector<Height> lipschitz_envelope(const Structure& s, const Links& links,
                                       std::vector<Height> bound, Height max_h, bool lower) {
  std::vector<std::vector<Index>> buckets(max_h + 2);
  for (Index i = 0; i < bound.size(); ++i) buckets[bound[i]].push_back(i);
  const auto visit_order = [&](std::size_t k) { return lower ? k : max_h + 1 - k; };
  for (std::size_t k = 0; k < buckets.size(); ++k) {
    const std::size_t level = visit_order(k);
    for (std::size_t j = 0; j < buckets[level].size(); ++j) {
      const Index u = buckets[level][j];
      if (bound[u] != level) continue;  // superseded
      for (const Direction d : all_directions) {
        const Index v = s.neighbour(u, d);
        if (v == no_index || !links.linked(s, u, v)) continue;
        const Height relaxed = lower ? bound[u] + 1 : bound[u] - 1;
        if (lower ? relaxed < bound[v] : relaxed > bound[v]) {
          bound[v] = relaxed;
          buckets[relaxed].push_back(v);
        }
      }
    }
  }
  return bound;
}

// Random heights 1..max_h that change by at most one along every link: the mean of a valley
// envelope and a hill envelope around sparse random seeds. The floor of the mean of two functions
// that change by at most 1 per link changes by at most 1 per link.
std::vector<Height> random_terrain(const Structure& s, const Links& links, Random& random,
                                   Height max_h) {
  const std::size_t cells = s.cell_count();
  std::vector<Height> valley_seeds(cells, max_h), hill_seeds(cells, 1);
  for (Index i = 0; i < cells; ++i) {
    if (random.below(16) == 0) valley_seeds[i] = static_cast<Height>(random.between(1, max_h));
    if (random.below(16) == 0) hill_seeds[i] = static_cast<Height>(random.between(1, max_h));
  }
  const auto valleys = lipschitz_envelope(s, links, std::move(valley_seeds), max_h, true);
  const auto hills = lipschitz_envelope(s, links, std::move(hill_seeds), max_h, false);
  std::vector<Height> heights(cells);
  for (Index i = 0; i < cells; ++i) heights[i] = (valleys[i] + hills[i]) / 2;
  return heights;
}

void require_size(Family f, const GeneratorOptions& o) {
  if (o.size < minimum_size(f))
    throw std::invalid_argument(fmt::format("the family {} needs --size of at least {} (got {})",
                                            to_string(f), minimum_size(f), o.size));
  if (o.size > 65536)
    throw std::invalid_argument(
        fmt::format("--size {} is too large: at most 65536 (a grid of 2^32 cells)", o.size));
  if (f != Family::flat && f != Family::rafts && (o.max_height < 3 || o.max_height > max_height))
    throw std::invalid_argument(
        fmt::format("the family {} needs --max-height between 3 and {} (got {})", to_string(f),
                    max_height, o.max_height));
}

// Canonical frame: start (0,0), exit (n-1,n-1).
Structure random_buildable_canonical(std::uint32_t n, Random& random, Height max_h) {
  Structure s = square(n, 1);
  const Links links = choose_links(s, random);
  const auto heights = random_terrain(s, links, random, max_h);
  for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, heights[i]);
  return s;
}

// Fig. 4's placement: the start in a corner and one exit in the opposite one. The other
// placements (several exits, a start anywhere) are drawn differently, from seeds of their own.
bool fig4_roles(const GeneratorOptions& o) {
  return o.start == StartPlacement::corner && o.exits == 1;
}

// The seed of a family's draw, with the placement mixed in unless it is Fig. 4's.
std::uint64_t family_seed(const GeneratorOptions& o, std::uint64_t multiplier) {
  std::uint64_t seed = o.seed * multiplier + o.size;
  if (!fig4_roles(o))
    seed ^= 0xBF58476D1CE4E5B9ull * (1 + 4 * o.exits + static_cast<std::uint64_t>(o.start));
  return seed;
}

// A full square of height 1 with the start and exits of `o` (place_square_roles) and a valid
// map of it (split_map).
std::pair<Structure, Map> square_with_roles(const GeneratorOptions& o, Random& random) {
  Structure s(o.size, o.size);
  for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, 1);
  generators::place_square_roles(s, o, random);
  Map map = split_map(s);
  return {std::move(s), std::move(map)};
}

// Links along a valid map of the flat square: each location but the start links to one of the
// neighbours pointing into it, and each location but an exit that no link leaves yet to one it
// points to. Heights that change by at most one along the links keep the map valid: every
// location keeps a traversable way in and out, and direction alone decides the rest (fact 4 of
// docs/compilers.md).
Links links_along(const Structure& s, const Map& map, Random& random) {
  Links links{std::vector<std::uint8_t>(s.cell_count(), 0),
              std::vector<std::uint8_t>(s.cell_count(), 0)};
  const auto link = [&](Index a, Index b) {
    (s.cell(a).row == s.cell(b).row ? links.east : links.south)[std::min(a, b)] = 1;
  };
  std::vector<std::uint8_t> has_out(s.cell_count(), 0);
  std::vector<Index> choices;
  const auto pick = [&](Index v, bool incoming) {
    choices.clear();
    for (const Direction d : all_directions)
      if (const Index u = s.neighbour(v, d);
          u != no_index && map.points(incoming ? u : v, incoming ? v : u))
        choices.push_back(u);
    return choices[random.below(choices.size())];
  };
  for (Index v = 0; v < s.cell_count(); ++v)
    if (!s.is_start(v)) {
      const Index u = pick(v, true);
      link(u, v);
      has_out[u] = 1;
    }
  for (Index v = 0; v < s.cell_count(); ++v)
    if (!s.is_exit(v) && !has_out[v]) link(v, pick(v, false));
  return links;
}

GeneratedStructure random_buildable(const GeneratorOptions& o) {
  Random random(family_seed(o, 0x9E3779B97F4A7C15ull));
  if (!fig4_roles(o)) {
    auto [s, map] = square_with_roles(o, random);
    const Links links = links_along(s, map, random);
    const auto heights = random_terrain(s, links, random, o.max_height);
    for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, heights[i]);
    return {std::move(s), std::move(map), {}};
  }
  const Structure canonical = random_buildable_canonical(o.size, random, o.max_height);
  const SquareSymmetry symmetry(o.size, static_cast<unsigned>(random.below(8)));
  return {symmetry.apply(canonical), symmetry.apply(canonical, east_south_map(canonical)), {}};
}

// Levels a random blob R of locations to the height of one neighbouring location q and moves
// every other neighbour of R two levels away, so that q is the only traversable way into R.
// R holds neither the start nor an exit.
void dig_pocket(Structure& s, Random& random, Height max_h) {
  const std::uint32_t n = s.rows();
  const Index start = s.start();
  const auto role = [&](Index v) { return v == start || s.is_exit(v); };
  // q: an inner location whose height leaves room for a moat two levels away. If there is none
  // (e.g. every inner height is 2 with max_h = 3), lower a random inner location to 1.
  std::vector<Index> candidates;
  for (std::uint32_t r = 1; r + 1 < n; ++r)
    for (std::uint32_t c = 1; c + 1 < n; ++c) {
      const Index i = s.index(r, c);
      if (!role(i) && (s.height(i) + 2 <= max_h || s.height(i) >= 3)) candidates.push_back(i);
    }
  Index q = no_index;
  if (candidates.empty()) {
    q = s.index(static_cast<std::uint32_t>(random.between(1, n - 2)),
                static_cast<std::uint32_t>(random.between(1, n - 2)));
    s.set_height(q, 1);
  } else {
    q = candidates[random.below(candidates.size())];
  }
  const Height level = s.height(q);
  const auto allowed = [&](Index v) { return v != no_index && v != q && !role(v); };
  Index seed = no_index;
  while (seed == no_index) {
    const Index v = s.neighbour(q, all_directions[random.below(4)]);
    if (allowed(v)) seed = v;
  }
  const std::size_t target = 1 + random.below(std::max<std::uint32_t>(1, n / 3));
  std::vector<std::uint8_t> in_blob(s.cell_count(), 0);
  std::vector<Index> blob, frontier{seed};
  while (!frontier.empty() && blob.size() < target) {
    const std::size_t k = random.below(frontier.size());
    const Index v = frontier[k];
    frontier[k] = frontier.back();
    frontier.pop_back();
    if (in_blob[v]) continue;
    in_blob[v] = 1;
    blob.push_back(v);
    for (const Direction d : all_directions) {
      const Index w = s.neighbour(v, d);
      if (allowed(w) && !in_blob[w]) frontier.push_back(w);
    }
  }
  const Height moat = level + 2 <= max_h ? level + 2 : level - 2;
  for (const Index v : blob) s.set_height(v, level);
  for (const Index v : blob)
    for (const Direction d : all_directions) {
      const Index w = s.neighbour(v, d);
      if (w != no_index && w != q && !in_blob[w]) s.set_height(w, moat);
    }
}

// A random buildable terrain with a pocket (dig_pocket): q is a cut vertex of the traversable
// graph, and check_biconnected proves that no map exists. Pockets whose moat happens to cut off
// other locations are retried a few times so that the structure stays connected and the proof
// is the cut vertex; failing that, disconnection is the proof.
GeneratedStructure random_unbuildable(const GeneratorOptions& o) {
  Random random(family_seed(o, 0xD1B54A32D192ED03ull));
  Structure terrain;
  if (fig4_roles(o)) {
    terrain = random_buildable_canonical(o.size, random, o.max_height);
  } else {
    auto [s, map] = square_with_roles(o, random);
    const auto heights = random_terrain(s, links_along(s, map, random), random, o.max_height);
    for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, heights[i]);
    terrain = std::move(s);
  }
  // The other placements are drawn where they lie: no symmetry.
  const SquareSymmetry symmetry(o.size, fig4_roles(o) ? static_cast<unsigned>(random.below(8)) : 0);
  constexpr int attempts = 32;
  for (int attempt = 1;; ++attempt) {
    Structure s = terrain;
    dig_pocket(s, random, o.max_height);
    s = symmetry.apply(s);
    const bool connected = !check_connected(s);
    if (connected || attempt == attempts) {
      const auto certificate = find_unbuildability_certificate(s);
      // The construction always yields one; fail loudly if it ever did not.
      if (!certificate) throw std::logic_error("random-unbuildable: no certificate");
      return {std::move(s), std::nullopt, certificate->reason};
    }
  }
}

// Ground cells that bridges and rafts fence off from the start's ground (along the grid border)
// become part of the raised network, so the ground stays connected.
void raise_enclosed_ground(Structure& s) {
  const auto ground = [&s](Index v) { return s.height(v) == 1; };
  const std::vector<std::uint8_t> seen = reachable_from(LocationGraph(s, ground), s.start());
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.height(i) == 1 && !seen[i]) s.set_height(i, 3);
}

// Rafts: ground at height 1 with the start in the top-left corner; 3 x 3 rafts at height 3 on a
// t x t lattice of pitch 5 with a ground margin of 2 around it, except that the last raft grows
// to fill the bottom-right corner, whose corner cell is the exit (its only neighbours are west and
// north, so the exit is not between two locations). Consecutive rafts along a boustrophedon
// through the lattice (ending at the last raft) are joined by one-cell-wide bridges (height 3)
// across the two-cell gaps, and one ramp cell (height 2) north of the first raft joins the rafts
// to the ground. (Ground fenced in by bridges, if any, is raised to raft height.)
// Why no map exists: the ramp is the only traversable step between ground and rafts, so every
// path from a ground location to the exit passes it; in every assembly order each ground
// location is placed before the ramp, among them the ramp's west and east neighbours, and the
// ramp would get inputs from both sides (Property 2). Yet the structure is connected and the
// traversable graph plus a start-exit edge is 2-connected, so the cheap checks pass.
//
// With more exits the bottom-left raft (and, for three, the top-right one, unless the ramp is
// above it) grows into its corner too, whose cell is an exit: every exit lies on the rafts, so
// the argument stands. The start may be any ground location (--start border, random): every
// ground location still comes before the ramp.
GeneratedStructure rafts(const GeneratorOptions& o) {
  constexpr std::int64_t side = 3, gap = 2, pitch = side + gap, margin = 2;
  const std::int64_t n = o.size;
  const std::int64_t t = raft_lattice(n);
  Structure s = square(o.size, 1);
  const bool grow_bottom_left = o.exits >= 2, grow_top_right = o.exits >= 3;
  const auto corner_of = [&](std::int64_t a, std::int64_t b) {
    return std::pair{margin + a * pitch, margin + b * pitch};
  };
  const auto raise = [&](std::int64_t r, std::int64_t c, Height h) {
    s.set_height(s.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c)), h);
  };
  for (std::int64_t a = 0; a < t; ++a)
    for (std::int64_t b = 0; b < t; ++b) {
      auto [top, left] = corner_of(a, b);
      const bool last = a == t - 1 && b == t - 1;
      const bool bottom_left = grow_bottom_left && a == t - 1 && b == 0;
      const bool top_right = grow_top_right && a == 0 && b == t - 1;
      const std::int64_t bottom = last || bottom_left ? n - 1 : top + side - 1;
      const std::int64_t right = last || top_right ? n - 1 : left + side - 1;
      if (bottom_left) left = 0;
      if (top_right) top = 0;
      for (std::int64_t r = top; r <= bottom; ++r)
        for (std::int64_t c = left; c <= right; ++c) raise(r, c, 3);
    }
  // The boustrophedon ends at the bottom-right raft, so the bottom lattice row runs eastwards.
  const auto eastwards = [&](std::int64_t a) { return (t - 1 - a) % 2 == 0; };
  for (std::int64_t a = 0; a < t; ++a) {
    for (std::int64_t b = 0; b + 1 < t; ++b) {
      const auto [top, left] = corner_of(a, b);
      for (std::int64_t k = 0; k < gap; ++k) raise(top + side / 2, left + side + k, 3);
    }
    if (a + 1 < t) {  // down at the end of this lattice row
      const auto [top, left] = corner_of(a, eastwards(a) ? t - 1 : 0);
      for (std::int64_t k = 0; k < gap; ++k) raise(top + side + k, left + side / 2, 3);
    }
  }
  const auto [first_top, first_left] = corner_of(0, eastwards(0) ? 0 : t - 1);
  raise(first_top - 1, first_left + side / 2, 2);
  raise_enclosed_ground(s);
  if (grow_bottom_left) s.add_exit(s.index(o.size - 1, 0));
  if (grow_top_right) s.add_exit(s.index(0, o.size - 1));
  if (o.start != StartPlacement::corner) {
    // A ground location (height 1: all ground is joined to the corner's after raising).
    Random random(family_seed(o, 0x8CB92BA72F3D8DD7ull));
    std::vector<Index> ground;
    for (Index v = 0; v < s.cell_count(); ++v) {
      const Cell c = s.cell(v);
      const bool border = c.row == 0 || c.col == 0 || c.row + 1 == o.size || c.col + 1 == o.size;
      if (s.height(v) == 1 && (border || o.start == StartPlacement::random)) ground.push_back(v);
    }
    s.set_start(ground[random.below(ground.size())]);
  }
  const auto certificate = find_unbuildability_certificate(s);
  if (!certificate) throw std::logic_error("rafts: construction produced no certificate");
  return {std::move(s), std::nullopt, certificate->reason};
}

}  // namespace

GeneratedStructure generate(Family family, const GeneratorOptions& options) {
  if (family == Family::terrain) return generate_terrain(options);
  if (family == Family::castle) return generate_castle(options);
  require_size(family, options);
  const std::uint32_t most = most_exits(family, options.size, options.start);
  if (options.exits < 1 || options.exits > most)
    throw std::invalid_argument(fmt::format(
        "the family {} has at most {} exit{} for --size {}{} (got --exits {}): an exit never lies "
        "between two locations, so on its full square only corners can be exits{}",
        to_string(family), most, most == 1 ? "" : "s", options.size,
        family == Family::rafts ? "" : fmt::format(" and --start {}", to_string(options.start)),
        options.exits,
        family == Family::rafts ? ", and only the corners the rafts reach keep it unbuildable"
                                : ""));
  switch (family) {
    case Family::flat: {
      if (!fig4_roles(options)) {
        Random random(family_seed(options, 0x94D049BB133111EBull));
        auto [s, map] = square_with_roles(options, random);
        return {std::move(s), std::move(map), {}};
      }
      Structure s = square(options.size, 1);
      Map map = east_south_map(s);
      return {std::move(s), std::move(map), {}};
    }
    case Family::random_buildable:
      return random_buildable(options);
    case Family::random_unbuildable:
      return random_unbuildable(options);
    case Family::rafts:
      return rafts(options);
    case Family::terrain:
    case Family::castle:
      break;  // above
  }
  throw std::invalid_argument("unknown family");
}

}  // namespace termes
