// The face encoding: valid maps as the models of a propositional formula of linear size
// (docs/compilers.md, "sat", proves each part). One Boolean per pair of neighbouring locations
// says which way its edge points; clauses state
//   - at each location (its "local conditions"): Property 2, all edges out of the start, all
//     edges into an exit, a traversable incoming edge unless it is the start, a traversable
//     outgoing edge unless it is an exit;
//   - at each face of the location graph (termes/model/location_graph_faces.hpp): not a directed
//     cycle, two clauses. With the start and every exit on the outer face this is all of
//     Property 1 given the local conditions; otherwise cycles around an inner start or exit are
//     cut lazily by the solver's caller (cycle_cut);
//   - implied constraints, which no valid map violates but which make the formula easy for a
//     CDCL solver: every face of a valid map with k exits has at most k "rising" angles (with
//     one exit: exactly one source and one sink on every face, the outer boundary included, so
//     a unit square is never alternating and the outer boundary is forced).
// The encoding knows no solver: it writes clauses to a ClauseSink.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/model/location_graph_faces.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// A literal in the DIMACS convention: variable k >= 1, its negation -k.
using Literal = int;

class ClauseSink {
 public:
  virtual ~ClauseSink() = default;
  virtual void add_clause(std::span<const Literal> clause) = 0;
};

struct MapSatEncodingOptions {
  // Two clauses per face: no face is a directed cycle (needed for acyclicity).
  bool face_cycles = true;
  // The implied "at most k rising angles per face" (k exits; for one exit: one source and one
  // sink per face). Only valid together with the local conditions of *every* location, so it
  // must be off when locations are guarded by selectors.
  bool face_switches = true;
  // Also "at most k falling angles" (equivalent to the rising bound, stated twice for the
  // propagation it adds).
  bool face_switches_both_ways = false;
  // Leave the switch bound out on unit squares (two clauses each): it is then stated only on the
  // larger faces, around holes and along the border.
  bool face_switches_on_squares = true;
  // The same two facts on the faces of the traversable subgraph T (steep edges left out), where
  // they differ from G's: T's faces are the regions bounded by cliffs, and every location has a
  // traversable way in and out and no opposite traversable inputs, so each face of T has at
  // most k rising angles too. Needs face_switches.
  bool traversable_faces = false;
  // Around every location whose eight surrounding cells are all locations, the eight-edge
  // cycle bounding its four unit squares is not directed either (two clauses): implied by the
  // four faces and the local conditions at the centre (docs/compilers.md, "sat").
  bool block_cycles = false;
  // With one exit: for every rectangle of the grid with the start at one corner whose four sides
  // are runs of locations, the opposite corner does not send both of its side edges out of it
  // (one binary clause per such corner; docs/compilers.md, "sat", proves it from the switch
  // count of the rectangle's boundary). Unit propagation then refutes at once what the solver
  // otherwise learns by reasoning across the whole rectangle, as around a bay far from the
  // start. Written by write() unless deferred, for the caller to add between solves
  // (write_rectangles). They hold only with one exit, every location's conditions and no absent
  // locations.
  bool start_rectangles = true;
  bool defer_rectangles = false;
  // Guard the local conditions of each location by a selector variable: the clause is active
  // when the selector is assumed true. For explaining unbuildability by a core of locations.
  bool location_selectors = false;
  // The clauses "a traversable incoming edge" and "a traversable outgoing edge" at each
  // location. Off when the caller states them itself because traversability is not fixed:
  // `termes repair` chooses the heights too (termes/repair/repair.hpp). Every other clause is about
  // directions only and holds whatever the heights, the face switch bounds included, as long as
  // the caller's clauses give every location a traversable way in and out. Needs
  // traversable_faces off (those faces are drawn from the target heights).
  bool traversable_ways = true;
};

class MapSatEncoding {
 public:
  // The structure must be well formed and outlive the encoding.
  MapSatEncoding(const Structure& structure, const MapSatEncodingOptions& options = {});

  const Structure& structure() const { return structure_; }
  // Throws std::bad_optional_access while released.
  const LocationEdges& edges() const { return edges_.value(); }
  // The edge table (16 bytes per cell: 1.6% of the peak at 10^6 locations) is not needed while
  // only the solver works: a caller may release it after write() and the phases, and must
  // restore it (rebuilt from the structure, the same numbering) before anything that names
  // edges: points, cycle_cut, write_rectangles (decode does without).
  void release_edges() { edges_.reset(); }
  void restore_edges() {
    if (!edges_) edges_.emplace(structure_);
  }
  std::size_t face_count() const { return face_count_; }

  // Writes every clause to `sink`, once: the faces are then released (at 10^6 locations they
  // are 4% of what the solver needs). Variables 1..edges().count() are the edges; auxiliaries
  // and selectors follow, up to variable_count(). Throws std::logic_error if called again.
  // Returns false if `stop` (may be null) said to stop before every clause was written.
  bool write(ClauseSink& sink, StopCondition* stop = nullptr);
  int variable_count() const { return variable_count_; }
  std::uint64_t clause_count() const { return clause_count_; }

  // For a caller whose structure may lose locations (termes repair --allow-remove): absent[v]
  // is a literal true where v is not a location after all (0: v always is one). Every clause
  // then holds only where the locations it concerns are present: Property 2 and the roles are
  // guarded by the absence of the locations they name, the clauses of each face by a new
  // literal implied by "all its locations present", numbered from next_variable on (a face of
  // G whose locations are all present is a face of the smaller graph, so its cycle clauses and
  // switch bounds still hold). The faces merged around a removed location have no clauses:
  // the caller must cut their cycles lazily. Call before write(); not with traversable_ways,
  // which would count edges to absent neighbours.
  void guard_by_presence(std::vector<Literal> absent, int& next_variable);
  // Whether guard_by_presence was called, and the absence literal of v (0: always present).
  bool guarded() const { return !absent_.empty(); }
  Literal absent(Index v) const { return absent_.empty() ? 0 : absent_[v]; }

  // Whether the start-rectangle clauses hold here (one exit, no selectors, no absent locations), and
  // writing them (nothing if they do not hold): at any time, before or after write(). Returns
  // the number of clauses written.
  bool rectangles_apply() const;
  std::uint64_t write_rectangles(ClauseSink& sink) const;
  // Whether write() left clauses for the caller's write_rectangles: the options ask for the
  // start-rectangle clauses, deferred, and they hold here.
  bool rectangles_deferred() const;

  // The literal "the edge between neighbours a and b points from a to b".
  Literal points(Index from, Index to) const;
  // The selector of a location (0 without location_selectors, or for a cell without location).
  Literal selector(Index location) const;
  // The location of a selector variable, or no_index.
  Index location_of_selector(int variable) const;

  // True iff the start and every exit lie on the outer face: then no cycle cut is ever needed.
  bool roles_on_outer_face() const { return roles_on_outer_face_; }
  // True iff every exit lies on the outer face of G: then, by fact 9, every inner face has
  // exactly two switches however many exits there are, and only the exits are sinks of the
  // outer face's walk (docs/compilers.md, "Several exits").
  bool exits_on_outer_face() const { return exits_on_outer_face_; }

  // The map of a model, given the value of each edge variable (true: the edge points east or
  // south).
  template <typename Value>
  Map decode(Value&& value) const {
    return decode(structure_, std::forward<Value>(value));
  }
  // The same for `remaining`, the structure with some guarded locations absent (same grid): the
  // edges between the locations that remain.
  template <typename Value>
  Map decode(const Structure& remaining, Value&& value) const {
    Map map(remaining);
    // Without the edge table, which may be released while the solver still holds the model.
    LocationEdges::Id e = 0;
    LocationEdges::for_each_in_order(structure_, [&](Index a, Direction, Index b) {
      const bool east_or_south = value(static_cast<int>(e++) + 1);
      if (!remaining.is_location(a) || !remaining.is_location(b)) return;
      if (east_or_south)
        map.set_edge(a, b);
      else
        map.set_edge(b, a);
    });
    return map;
  }
  // The clause excluding a directed cycle (locations in the order of its edges): one of its
  // edges points the other way, or (with guard_by_presence) one of its locations is absent.
  // Sound in every encoding: no valid map has a cycle.
  std::vector<Literal> cycle_cut(std::span<const Index> cycle) const;

 private:
  void write_location(ClauseSink& sink, Index v) const;
  void write_block_cycle(ClauseSink& sink, Index centre) const;
  // The faces of G or of T with the first auxiliary variable of each face's counter; `skip`
  // marks faces of T that are faces of G as well (written once, with G).
  struct FaceSystem {
    std::optional<LocationGraphFaces> faces;
    std::vector<int> auxiliary_start;
    std::vector<std::uint8_t> skip;
    // Every exit lies on the system's outer face (fact 9 applies to it).
    bool exits_on_outer = false;
  };
  // The most rising angles face f of `faces` has in a valid map: the number of exits k, or 1 on
  // an inner face of G when every exit lies on the outer face (fact 9).
  unsigned rising_angle_bound(const FaceSystem& system, LocationGraphFaces::Id f) const;
  // Numbers the counters' auxiliaries of `system` from *next on.
  void allocate_auxiliaries(FaceSystem& system, std::size_t& next) const;
  bool write_faces(ClauseSink& sink, FaceSystem& system, StopCondition* stop) const;
  // `agrees` and `clause` are scratch space, kept between faces.
  void write_face(ClauseSink& sink, const FaceSystem& system, LocationGraphFaces::Id f,
                  int first_auxiliary, std::vector<Literal>& agrees,
                  std::vector<Literal>& clause) const;
  // Fact 9's binary clauses on the outer walk of G (`agrees`: its darts' literals).
  void write_outer_walk_sinks(ClauseSink& sink, const LocationGraphFaces& faces,
                              std::span<const Literal> agrees) const;
  // At most `k` of the cyclic positions i with !a[i] && a[i+1] (rising) - or, with `falling`,
  // with a[i] && !a[i+1] - by Sinz's sequential counter, on (n - 1) k auxiliaries from
  // first_auxiliary.
  void write_at_most_switches(ClauseSink& sink, std::span<const Literal> agrees, unsigned k,
                              bool falling, int first_auxiliary) const;
  // With a guard (guard_by_presence), the clause is written with the guard's literals added.
  void emit(ClauseSink& sink, std::span<const Literal> clause) const {
    ++clause_count_;
    if (guard_.empty()) {
      sink.add_clause(clause);
      return;
    }
    guarded_.assign(clause.begin(), clause.end());
    guarded_.insert(guarded_.end(), guard_.begin(), guard_.end());
    sink.add_clause(guarded_);
  }
  // The absence literals of these locations (0 for those always present), as the guard.
  void guard_by_absence_of(std::initializer_list<Index> locations) const;
  Literal dart_agrees(Dart d) const {
    const auto variable = static_cast<Literal>(edge_of(d)) + 1;
    return (d & 1u) ? -variable : variable;
  }

  const Structure& structure_;
  MapSatEncodingOptions options_;
  std::optional<LocationEdges> edges_;
  FaceSystem location_graph_faces_;  // G's, until write()
  FaceSystem traversable_faces_;     // T's, until write(), if options_.traversable_faces
  std::size_t face_count_ = 0;
  bool roles_on_outer_face_ = false;
  bool exits_on_outer_face_ = false;
  int variable_count_ = 0;
  int first_selector_ = 0;
  mutable std::uint64_t clause_count_ = 0;  // counted by the const helpers of write()
  // guard_by_presence: per cell its absence literal (empty: every location stays); per face of
  // G the literal "all its locations present" (0: none of them can be absent).
  std::vector<Literal> absent_;
  std::vector<Literal> face_present_;
  mutable std::vector<Literal> guard_;    // added to every clause emitted now
  mutable std::vector<Literal> guarded_;  // scratch: a clause with its guard
};

}  // namespace termes
