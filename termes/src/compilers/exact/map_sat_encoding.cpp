#include "termes/compilers/exact/map_sat_encoding.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "termes/compilers/csp_models/dynamic_topological_order.hpp"

namespace termes {

namespace {

// Auxiliary variables of the sequential counter for "at most k switches" on a walk of `length`
// darts, or 0 if no counter is written (the bound holds trivially, or a unit square with k = 1
// gets two plain clauses).
std::size_t counter_variables(std::size_t length, unsigned k) {
  if (2 * k >= length) return 0;  // a cyclic walk of length L has at most L/2 rising angles
  if (length == 4) return 0;      // k = 1: "not alternating", two clauses
  return (length - 1) * k;
}

}  // namespace

MapSatEncoding::MapSatEncoding(const Structure& structure, const MapSatEncodingOptions& options)
    : structure_(structure), options_(options), edges_(structure) {
  if (options_.location_selectors && options_.face_switches)
    throw std::invalid_argument(
        "the face switch bounds hold only when every location's conditions hold: they cannot be "
        "combined with location selectors");
  if (!options_.traversable_ways && options_.traversable_faces)
    throw std::invalid_argument(
        "the traversable faces are drawn from the target heights: they need the traversable "
        "ways of the encoding itself");
  const LocationGraphFaces& faces = location_graph_faces_.faces.emplace(structure, *edges_);
  face_count_ = faces.count();
  exits_on_outer_face_ = true;
  for (const Index e : structure.exits()) exits_on_outer_face_ &= on_outer_face(faces, e);
  location_graph_faces_.exits_on_outer = exits_on_outer_face_;
  roles_on_outer_face_ = exits_on_outer_face_ && on_outer_face(faces, structure.start());

  std::size_t next = edges_->count() + 1;
  location_graph_faces_.skip.assign(faces.count(), 0);
  allocate_auxiliaries(location_graph_faces_, next);
  if (options_.face_switches && options_.traversable_faces) {
    // A face of T is one of G if all its darts bound the same face of G, of the same length.
    const LocationGraphFaces& t = traversable_faces_.faces.emplace(structure, *edges_, true);
    traversable_faces_.skip.assign(t.count(), 0);
    // Fact 9 holds for T as for G: in a valid map T is connected, and every location but the
    // start and the exits has a traversable way in and out and no opposite traversable inputs.
    traversable_faces_.exits_on_outer = t.outer_face() != LocationGraphFaces::none;
    for (const Index e : structure.exits())
      traversable_faces_.exits_on_outer &= on_outer_face(t, e);
    for (LocationGraphFaces::Id f = 0; f < t.count(); ++f) {
      const std::span<const Dart> walk = t.walk(f);
      const LocationGraphFaces::Id g = faces.face_on_right_of(walk.front());
      traversable_faces_.skip[f] =
          faces.walk(g).size() == walk.size() && std::all_of(walk.begin(), walk.end(), [&](Dart d) {
            return faces.face_on_right_of(d) == g;
          });
    }
    allocate_auxiliaries(traversable_faces_, next);
  }
  if (options_.location_selectors) {
    first_selector_ = static_cast<int>(next);
    next += structure.cell_count();
  }
  if (next > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
    throw std::length_error("the structure is too large for the SAT encoding");
  variable_count_ = static_cast<int>(next - 1);
}

unsigned MapSatEncoding::rising_angle_bound(const FaceSystem& system,
                                            LocationGraphFaces::Id f) const {
  const auto k = static_cast<unsigned>(structure_.exits().size());
  // Fact 9: with every exit on the outer face (of G, or of T for T's faces), every inner face
  // has exactly two switches in a valid map, however many exits there are.
  return system.exits_on_outer && f != system.faces->outer_face() ? 1 : k;
}

void MapSatEncoding::allocate_auxiliaries(FaceSystem& system, std::size_t& next) const {
  if (!options_.face_switches) return;
  const unsigned directions = options_.face_switches_both_ways ? 2 : 1;
  const LocationGraphFaces& faces = *system.faces;
  system.auxiliary_start.assign(faces.count(), 0);
  for (LocationGraphFaces::Id f = 0; f < faces.count(); ++f) {
    if (system.skip[f]) continue;
    system.auxiliary_start[f] = static_cast<int>(next);
    next += directions * counter_variables(faces.walk(f).size(), rising_angle_bound(system, f));
    if (next > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
      throw std::length_error("the structure is too large for the SAT encoding");
  }
}

Literal MapSatEncoding::points(Index from, Index to) const {
  const Direction d = direction_between(structure_, from, to);
  const LocationEdges::Id e = edges().toward(from, d);
  const auto variable = static_cast<Literal>(e) + 1;
  return d == Direction::east || d == Direction::south ? variable : -variable;
}

Literal MapSatEncoding::selector(Index location) const {
  if (!options_.location_selectors || !structure_.is_location(location)) return 0;
  return first_selector_ + static_cast<Literal>(location);
}

Index MapSatEncoding::location_of_selector(int variable) const {
  if (!options_.location_selectors || variable < first_selector_ ||
      variable >= first_selector_ + static_cast<int>(structure_.cell_count()))
    return no_index;
  return static_cast<Index>(variable - first_selector_);
}

void MapSatEncoding::guard_by_presence(std::vector<Literal> absent, int& next_variable) {
  if (!location_graph_faces_.faces)
    throw std::logic_error("MapSatEncoding::guard_by_presence: the clauses were written already");
  if (options_.traversable_ways || options_.traversable_faces || options_.block_cycles)
    throw std::invalid_argument(
        "absent locations need the caller to state the traversable ways (traversable_ways off), "
        "and no traversable faces or block cycles");
  if (absent.size() != structure_.cell_count())
    throw std::invalid_argument("guard_by_presence: one absence literal per cell is needed");
  for (const Index v : structure_.exits())
    if (absent[v] != 0) throw std::invalid_argument("guard_by_presence: an exit cannot be absent");
  if (absent[structure_.start()] != 0)
    throw std::invalid_argument("guard_by_presence: the start cannot be absent");
  absent_ = std::move(absent);
  const LocationGraphFaces& faces = *location_graph_faces_.faces;
  face_present_.assign(faces.count(), 0);
  for (LocationGraphFaces::Id f = 0; f < faces.count(); ++f)
    for (const Dart d : faces.walk(f))
      if (absent_[faces.tail(d)] != 0) {
        face_present_[f] = next_variable++;
        break;
      }
}

void MapSatEncoding::guard_by_absence_of(std::initializer_list<Index> locations) const {
  guard_.clear();
  if (absent_.empty()) return;
  for (const Index v : locations)
    if (v != no_index && absent_[v] != 0) guard_.push_back(absent_[v]);
}

namespace {
// Every 4096 steps of writing, whether to stop (the clock is read only then).
bool stop_now(StopCondition* stop, std::size_t step) {
  return stop != nullptr && (step & 4095u) == 0 && stop->should_stop_now(0);
}
}  // namespace

bool MapSatEncoding::write(ClauseSink& sink, StopCondition* stop) {
  if (!location_graph_faces_.faces)
    throw std::logic_error("MapSatEncoding::write: the clauses were written already");
  // The faces first, so that their memory is freed before the location clauses arrive.
  if (!write_faces(sink, location_graph_faces_, stop)) return false;
  if (!write_faces(sink, traversable_faces_, stop)) return false;
  for (Index v = 0; v < structure_.cell_count(); ++v) {
    if (stop_now(stop, v)) return false;
    if (!structure_.is_location(v)) continue;
    write_location(sink, v);
    if (options_.block_cycles) write_block_cycle(sink, v);
  }
  if (!options_.defer_rectangles) write_rectangles(sink);
  return true;
}

bool MapSatEncoding::rectangles_apply() const {
  // The proof (docs/compilers.md) needs every inner face to have exactly two switches: with one
  // exit by fact 8, with several when they all lie on the outer face (fact 9).
  return (structure_.exits().size() == 1 || exits_on_outer_face_) && !options_.location_selectors &&
         absent_.empty();
}

bool MapSatEncoding::rectangles_deferred() const {
  return options_.start_rectangles && options_.defer_rectangles && rectangles_apply();
}

namespace {

// Calls f(dy, dx, r, c) for every rectangle with `corner` at one corner and (r, c) at the
// opposite one, r = corner row + dy i, c = corner column + dx j with i, j >= 1, whose four sides
// (the corner's row and column, and those of (r, c)) are runs of locations. In time linear in
// the rectangles' cells: the runs of each row and column from the corner's are counted once.
template <typename F>
void for_each_rectangle_from(const Structure& s, Index corner, F&& f) {
  const auto rows = static_cast<std::int64_t>(s.rows()), cols = static_cast<std::int64_t>(s.cols());
  const auto is_location = [&](std::int64_t r, std::int64_t c) {
    return r >= 0 && c >= 0 && r < rows && c < cols &&
           s.is_location(s.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c)));
  };
  // The number of locations in a straight line after (r, c), stepping by (dr, dc).
  const auto run = [&](std::int64_t r, std::int64_t c, std::int64_t dr, std::int64_t dc) {
    std::int64_t k = 0;
    while (is_location(r + (k + 1) * dr, c + (k + 1) * dc)) ++k;
    return k;
  };
  const Cell at = s.cell(corner);
  const std::int64_t r0 = at.row, c0 = at.col;
  std::vector<std::int64_t> row_runs, column_runs;
  for (const std::int64_t dy : {-1, 1})
    for (const std::int64_t dx : {-1, 1}) {
      const std::int64_t down = run(r0, c0, dy, 0), across = run(r0, c0, 0, dx);
      row_runs.assign(static_cast<std::size_t>(down) + 1, 0);
      for (std::int64_t i = 1; i <= down; ++i) row_runs[i] = run(r0 + dy * i, c0, 0, dx);
      column_runs.assign(static_cast<std::size_t>(across) + 1, 0);
      for (std::int64_t j = 1; j <= across; ++j) column_runs[j] = run(r0, c0 + dx * j, dy, 0);
      for (std::int64_t i = 1; i <= down; ++i)
        for (std::int64_t j = 1; j <= std::min(across, row_runs[i]); ++j)
          if (column_runs[j] >= i) f(dy, dx, r0 + dy * i, c0 + dx * j);
    }
}

}  // namespace

std::uint64_t MapSatEncoding::write_rectangles(ClauseSink& sink) const {
  if (!options_.start_rectangles || !rectangles_apply()) return 0;
  guard_.clear();
  std::uint64_t written = 0;
  const Structure& s = structure_;
  const auto at = [&](std::int64_t r, std::int64_t c) {
    return s.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c));
  };
  // The corner opposite the start: not both of its side edges out of it.
  for_each_rectangle_from(
      s, s.start(), [&](std::int64_t dy, std::int64_t dx, std::int64_t r, std::int64_t c) {
        const Index v = at(r, c);
        const std::array<Literal, 2> clause{-points(v, at(r, c - dx)), -points(v, at(r - dy, c))};
        emit(sink, clause);
        ++written;
      });
  return written;
}

void MapSatEncoding::write_block_cycle(ClauseSink& sink, Index centre) const {
  const Cell c = structure_.cell(centre);
  if (c.row == 0 || c.col == 0 || c.row + 1 >= structure_.rows() || c.col + 1 >= structure_.cols())
    return;
  std::array<Index, 8> ring{};  // clockwise from the north-west corner
  const int dr[8] = {-1, -1, -1, 0, 1, 1, 1, 0}, dc[8] = {-1, 0, 1, 1, 1, 0, -1, -1};
  for (int k = 0; k < 8; ++k) {
    ring[k] = structure_.index(static_cast<std::uint32_t>(static_cast<int>(c.row) + dr[k]),
                               static_cast<std::uint32_t>(static_cast<int>(c.col) + dc[k]));
    if (!structure_.is_location(ring[k])) return;
  }
  std::array<Literal, 8> clockwise{}, counterclockwise{};
  for (int k = 0; k < 8; ++k) {
    clockwise[k] = -points(ring[k], ring[(k + 1) % 8]);
    counterclockwise[k] = -points(ring[(k + 1) % 8], ring[k]);
  }
  emit(sink, clockwise);
  emit(sink, counterclockwise);
}

bool MapSatEncoding::write_faces(ClauseSink& sink, FaceSystem& system, StopCondition* stop) const {
  if (!system.faces) return true;
  std::vector<Literal> agrees, clause;
  for (LocationGraphFaces::Id f = 0; f < system.faces->count(); ++f) {
    if (stop_now(stop, f)) return false;
    if (!system.skip[f])
      write_face(sink, system, f, system.auxiliary_start.empty() ? 0 : system.auxiliary_start[f],
                 agrees, clause);
  }
  guard_.clear();
  system.faces.reset();
  std::vector<int>().swap(system.auxiliary_start);
  std::vector<std::uint8_t>().swap(system.skip);
  return true;
}

// The local conditions at v (docs/compilers.md, "sat": the clauses at a location).
void MapSatEncoding::write_location(ClauseSink& sink, Index v) const {
  guard_.clear();
  const Literal guard = -selector(v);  // 0: unguarded
  std::array<Literal, 5> clause{};
  std::size_t size = 0;
  const auto begin = [&] {
    size = 0;
    if (guard != 0) clause[size++] = guard;
  };
  const auto finish = [&] { emit(sink, std::span<const Literal>(clause.data(), size)); };
  std::array<Index, 4> neighbour{};
  for (const Direction d : all_directions)
    neighbour[static_cast<unsigned>(d)] = structure_.neighbour(v, d);

  const bool start = structure_.is_start(v), exit = structure_.is_exit(v);
  if (start || exit) {  // Property 5: every edge out of the start, into an exit
    for (const Index u : neighbour)
      if (u != no_index) {
        guard_by_absence_of({u});
        begin();
        clause[size++] = start ? points(v, u) : points(u, v);
        finish();
      }
    guard_.clear();
  }
  if (!start) {
    // Property 2: not both west and east, nor both north and south, point into v.
    for (const auto& [a, b] : {std::pair{Direction::west, Direction::east},
                               std::pair{Direction::north, Direction::south}}) {
      const Index x = neighbour[static_cast<unsigned>(a)], y = neighbour[static_cast<unsigned>(b)];
      if (x == no_index || y == no_index) continue;
      guard_by_absence_of({x, y, v});
      begin();
      clause[size++] = -points(x, v);
      clause[size++] = -points(y, v);
      finish();
    }
    guard_.clear();
    // A traversable incoming edge; already true (and left out) at an exit with a traversable
    // neighbour, or beside the start traversably, unless the roles are guarded by selectors.
    const bool satisfied_by_roles =
        !options_.location_selectors &&
        std::any_of(neighbour.begin(), neighbour.end(), [&](Index u) {
          return u != no_index && (exit || structure_.is_start(u)) && structure_.traversable(u, v);
        });
    if (options_.traversable_ways && !satisfied_by_roles) {
      begin();
      for (const Index u : neighbour)
        if (u != no_index && structure_.traversable(u, v)) clause[size++] = points(u, v);
      finish();
    }
  }
  if (!exit) {
    // A traversable outgoing edge. Left out where Property 2's clause above subsumes it (two
    // opposite traversable neighbours cannot both point in: about every inner location), and
    // next to an exit, which every edge points into, unless the roles are guarded by selectors.
    const auto traversable_toward = [&](Direction d) {
      const Index u = neighbour[static_cast<unsigned>(d)];
      return u != no_index && structure_.traversable(u, v);
    };
    const bool subsumed =
        !start && ((traversable_toward(Direction::west) && traversable_toward(Direction::east)) ||
                   (traversable_toward(Direction::north) && traversable_toward(Direction::south)));
    const bool satisfied_by_roles =
        !options_.location_selectors &&
        std::any_of(neighbour.begin(), neighbour.end(), [&](Index u) {
          return u != no_index && structure_.is_exit(u) && structure_.traversable(u, v);
        });
    if (options_.traversable_ways && !subsumed && !satisfied_by_roles) {
      begin();
      for (const Index u : neighbour)
        if (u != no_index && structure_.traversable(u, v)) clause[size++] = points(v, u);
      finish();
    }
  }
}

void MapSatEncoding::write_face(ClauseSink& sink, const FaceSystem& system,
                                LocationGraphFaces::Id f, int first_auxiliary,
                                std::vector<Literal>& agrees, std::vector<Literal>& clause) const {
  const LocationGraphFaces& faces = *system.faces;
  const std::span<const Dart> walk = faces.walk(f);
  // Only G's faces are guarded (traversable faces and selectors do not combine with absence).
  guard_.clear();
  if (!face_present_.empty() && &system == &location_graph_faces_ && face_present_[f] != 0) {
    // "All its locations present" implies the literal: a clause over the absence literals.
    clause.assign({face_present_[f]});
    for (const Dart d : walk)
      if (const Literal a = absent_[faces.tail(d)]; a != 0) clause.push_back(a);
    std::sort(clause.begin(), clause.end());
    clause.erase(std::unique(clause.begin(), clause.end()), clause.end());
    emit(sink, clause);
    guard_.push_back(-face_present_[f]);
  }
  agrees.resize(walk.size());
  for (std::size_t i = 0; i < walk.size(); ++i) agrees[i] = dart_agrees(walk[i]);
  if (options_.face_cycles) {
    // Not all darts agree with the map, and not all disagree. A walk passing an edge both ways
    // can never be a directed cycle: both clauses would be tautologies.
    bool passes_twice = false;
    for (const Dart d : walk) passes_twice |= faces.face_on_right_of(reverse(d)) == f;
    if (!passes_twice) {
      clause.resize(agrees.size());
      for (std::size_t i = 0; i < agrees.size(); ++i) clause[i] = -agrees[i];
      emit(sink, clause);
      emit(sink, agrees);
    }
  }
  if (!options_.face_switches) return;
  const unsigned k = rising_angle_bound(system, f);
  if (k > 1 && f == faces.outer_face() && system.exits_on_outer)
    write_outer_walk_sinks(sink, faces, agrees);
  if (2 * k >= walk.size()) return;
  if (walk.size() == 4) {
    if (!options_.face_switches_on_squares) return;
    // k = 1 on a unit square: not alternating (agree, disagree, agree, disagree or the reverse).
    const std::array<Literal, 4> one{-agrees[0], agrees[1], -agrees[2], agrees[3]};
    const std::array<Literal, 4> other{agrees[0], -agrees[1], agrees[2], -agrees[3]};
    emit(sink, one);
    emit(sink, other);
    return;
  }
  const int first = first_auxiliary;
  write_at_most_switches(sink, agrees, k, false, first);
  if (options_.face_switches_both_ways)
    write_at_most_switches(sink, agrees, k, true,
                           first + static_cast<int>(counter_variables(walk.size(), k)));
}

// Fact 9: walking the outer face of G, only the exits are sinks. At the angle between the dart
// arriving at v and the one leaving it, not both walk edges point into v: one binary clause per
// angle (a unit clause at a dead end, where the walk returns along the same edge). Written under
// the guard of the angle's three locations: with all three present the angle lies in the outer
// face of any smaller graph too.
void MapSatEncoding::write_outer_walk_sinks(ClauseSink& sink, const LocationGraphFaces& faces,
                                            std::span<const Literal> agrees) const {
  const std::span<const Dart> walk = faces.walk(faces.outer_face());
  const std::size_t n = walk.size();
  const std::vector<Literal> face_guard = guard_;
  for (std::size_t i = 0; i < n; ++i) {
    const Dart in = walk[i], out = walk[(i + 1) % n];
    const Index v = faces.head(in);
    if (structure_.is_exit(v) || structure_.is_start(v)) continue;
    guard_by_absence_of({faces.tail(in), v, faces.head(out)});
    const Literal into_v = agrees[i], out_of_v_along_walk = agrees[(i + 1) % n];
    if (out_of_v_along_walk == -into_v) {
      const std::array<Literal, 1> clause{-into_v};
      emit(sink, clause);
    } else {
      const std::array<Literal, 2> clause{-into_v, out_of_v_along_walk};
      emit(sink, clause);
    }
  }
  guard_ = face_guard;
}

void MapSatEncoding::write_at_most_switches(ClauseSink& sink, std::span<const Literal> agrees,
                                            unsigned k, bool falling, int first_auxiliary) const {
  // Sinz ("Towards an optimal CNF encoding of Boolean cardinality constraints", CP 2005): the
  // counter s(i, j), 0 <= i < n - 1, 1 <= j <= k, means "at least j switches among the angles
  // 0..i". The switch x_i (at the angle after dart i) is never a variable of its own: it occurs
  // only negated, as "a[i] or not a[i+1]" (rising) or "not a[i] or a[i+1]" (falling).
  const std::size_t n = agrees.size();
  const auto s = [&](std::size_t i, unsigned j) {
    return first_auxiliary + static_cast<Literal>(i * k + (j - 1));
  };
  std::vector<Literal> clause;
  const auto start_with_not_switch = [&](std::size_t i) {
    clause.clear();
    const Literal here = agrees[i], after = agrees[(i + 1) % n];
    clause.push_back(falling ? -here : here);
    clause.push_back(falling ? after : -after);
  };
  const auto add = [&](std::initializer_list<Literal> more) {
    clause.insert(clause.end(), more);
    emit(sink, clause);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 1 < n) {
      start_with_not_switch(i);  // x_i -> s(i, 1)
      add({s(i, 1)});
      for (unsigned j = 1; j <= k && i > 0; ++j) {
        clause.clear();  // s(i-1, j) -> s(i, j)
        add({-s(i - 1, j), s(i, j)});
        if (j > 1) {  // x_i and s(i-1, j-1) -> s(i, j)
          start_with_not_switch(i);
          add({-s(i - 1, j - 1), s(i, j)});
        }
      }
      if (i == 0)
        for (unsigned j = 2; j <= k; ++j) {
          clause.clear();
          add({-s(0, j)});
        }
    }
    if (i > 0) {  // x_i and s(i-1, k) -> false
      start_with_not_switch(i);
      add({-s(i - 1, k)});
    }
  }
}

std::vector<Literal> MapSatEncoding::cycle_cut(std::span<const Index> cycle) const {
  std::vector<Literal> clause;
  clause.reserve(cycle.size());
  for (std::size_t i = 0; i < cycle.size(); ++i)
    clause.push_back(-points(cycle[i], cycle[(i + 1) % cycle.size()]));
  for (const Index v : cycle)
    if (const Literal a = absent(v); a != 0) clause.push_back(a);
  return clause;
}

}  // namespace termes
