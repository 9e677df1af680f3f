// The location graph G of a structure as a plane graph, and its faces. G has every location as a
// vertex and every pair of 4-adjacent locations as an edge, traversable or not (steep edges get a
// direction in the map too), drawn as the grid: each location at its cell centre, each edge as
// the segment between two centres. Its faces are the unit squares between four locations and the
// larger regions around holes and along the border; docs/compilers.md, "sat", shows why they
// matter: with the start and the exits on the outer face, a map satisfying the local conditions
// is acyclic iff no face is a directed cycle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "termes/model/structure.hpp"

namespace termes {

// The edges of G, numbered 0..count()-1 in the order of for_each_adjacent_pair (row-major by the
// west or north endpoint, the east edge before the south edge). Memory: 8 bytes per cell and 4
// per edge.
class LocationEdges {
 public:
  using Id = std::uint32_t;
  static constexpr Id none = ~Id{0};

  // Throws std::length_error if the structure has 2^31 edges or more.
  explicit LocationEdges(const Structure& structure);

  // Calls f(a, d, b) for every pair of neighbouring locations, b east or south (d) of a, in the order
  // of the edges' numbers (cells in index order, east before south): the numbering without the
  // table, for a caller that has released it.
  template <typename F>
  static void for_each_in_order(const Structure& structure, F&& f) {
    for (Index a = 0; a < structure.cell_count(); ++a) {
      if (!structure.is_location(a)) continue;
      for (const Direction d : {Direction::east, Direction::south})
        if (const Index b = structure.neighbour(a, d); b != no_index) f(a, d, b);
    }
  }

  std::size_t count() const { return first_.size(); }
  // The edge from i to its east (south) neighbour, or none.
  Id east(Index i) const { return east_[i]; }
  Id south(Index i) const { return south_[i]; }
  // The edge from i in direction d, or none.
  Id toward(Index i, Direction d) const;
  // The west or north endpoint, and the east or south one.
  Index first(Id e) const { return first_[e]; }
  Index second(Id e) const { return east_[first_[e]] == e ? first_[e] + 1 : first_[e] + cols_; }

 private:
  std::uint32_t cols_;
  std::vector<Id> east_, south_;  // per cell
  std::vector<Index> first_;      // per edge
};

// A dart is an edge with a direction of travel: dart 2e runs from first(e) to second(e) (east or
// south), dart 2e + 1 the other way.
using Dart = std::uint32_t;
constexpr LocationEdges::Id edge_of(Dart d) { return d >> 1; }
constexpr Dart reverse(Dart d) { return d ^ 1u; }
constexpr Dart forward_dart(LocationEdges::Id e) { return 2 * e; }

// The faces of G, each as the closed walk of darts that keeps the face on its right: clockwise
// around a bounded face, counterclockwise around the outer one. Every dart lies on exactly one
// walk; a walk passes an edge in both directions where G is thin (a corridor, a dead end), and
// a location as often as it touches the face in separate angles. Traced in O(E) from the grid's
// rotation system: arriving at v from u, the walk leaves along the first edge counterclockwise
// from the edge back to u. Memory: 8 bytes per dart, 4 per face.
//
// G should be connected (as it is for every buildable structure): otherwise each component has
// a walk of its own around its outside, and outer_face() names only the first component's.
class LocationGraphFaces {
 public:
  using Id = std::uint32_t;

  // The faces of G, or with `traversable_only` those of its traversable subgraph T (steep edges
  // left out: T's faces are unions of G's; the darts of steep edges then lie on no walk and
  // face_on_right_of gives `none` for them).
  LocationGraphFaces(const Structure& structure, const LocationEdges& edges,
                     bool traversable_only = false);
  static constexpr Id none = ~Id{0};

  std::size_t count() const { return walk_start_.size() - 1; }
  // The walk around face f, darts in order (the head of each is the tail of the next).
  std::span<const Dart> walk(Id f) const {
    return {darts_.data() + walk_start_[f], darts_.data() + walk_start_[f + 1]};
  }
  Id face_on_right_of(Dart d) const { return face_of_dart_[d]; }
  // The unbounded face around the first location in row-major order, or `none` if that
  // location has no edge (a component of its own, as in a structure of one location).
  Id outer_face() const { return outer_; }

  Index tail(Dart d) const;
  Index head(Dart d) const { return tail(reverse(d)); }

 private:
  const LocationEdges& edges_;
  std::vector<Dart> darts_;                // all walks, one after the other
  std::vector<std::uint32_t> walk_start_;  // walk f is darts_[walk_start_[f] .. walk_start_[f+1])
  std::vector<Id> face_of_dart_;
  Id outer_ = 0;
};

// True iff location v lies on the outer face of G (some dart of the outer walk leaves v); false
// where outer_face() is none.
bool on_outer_face(const LocationGraphFaces& faces, Index v);

}  // namespace termes
