// bfd-planar: breadth-first disassembly (Sec. 6, Alg. 1) with an exact cut-vertex test in
// near-constant time from the planar embedding of the grid (fact 6 of docs/compilers.md; derivation in
// docs/compilers.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <boost/pending/disjoint_sets.hpp>

#include "bfd/disassembly.hpp"
#include "termes/compilers/compiler.hpp"

namespace termes::bfd {

// The geometry of the planar cut-vertex test (fact 6 of docs/compilers.md), shared by
// PlanarFaceConnectivity below and by the undoable faces of the exact compiler's search: the
// (rows+1) x (cols+1) corner squares, which squares start in one face, and the squares in the
// angles of a location.
class CornerSquares {
 public:
  using Square = std::uint32_t;
  // Throws std::length_error if the grid has 2^32 - 1 corner squares or more.
  explicit CornerSquares(const DisassemblyState& state);
  std::size_t count() const { return count_; }

  // The corner squares around cell v, in the order NE, SE, SW, NW: the square clockwise after
  // the edge in direction d is around(v)[d].
  std::array<Square, 4> around(Index v) const {
    const GridNeighbours& grid = state_.grid();
    const std::uint32_t row = grid.row(v);
    const Square north_west = row * square_cols_ + grid.col(v, row);
    const Square south_west = north_west + square_cols_;
    return {north_west + 1, south_west + 1, south_west, north_west};
  }
  Square at(std::uint32_t row, std::uint32_t col) const { return row * square_cols_ + col; }

  // The faces before any removal of the state's: calls unite(a, b) for squares that start in one
  // face (all border squares; the two squares beside every absent edge: no location, removed, or
  // too steep) and present_edge() once per present edge.
  template <typename Unite, typename Present>
  void join_initial_faces(Unite&& unite, Present&& present_edge) const {
    const Structure& s = state_.structure();
    const std::uint32_t rows = s.rows(), cols = s.cols();
    for (std::uint32_t c = 1; c <= cols; ++c)
      unite(at(0, 0), at(0, c)), unite(at(0, 0), at(rows, c));
    for (std::uint32_t r = 1; r <= rows; ++r)
      unite(at(0, 0), at(r, 0)), unite(at(0, 0), at(r, cols));
    const auto present = [&](Index a, Index b) {
      return state_.is_unremoved_location(a) && state_.is_unremoved_location(b) &&
             s.traversable(a, b);
    };
    // Below an east edge, right of a south edge.
    for (std::uint32_t r = 0; r < rows; ++r)
      for (std::uint32_t c = 0; c < cols; ++c) {
        const Index v = s.index(r, c);
        if (c + 1 < cols) {
          if (present(v, v + 1))
            present_edge();
          else
            unite(at(r, c + 1), at(r + 1, c + 1));
        }
        if (r + 1 < rows) {
          if (present(v, v + cols))
            present_edge();
          else
            unite(at(r + 1, c), at(r + 1, c + 1));
        }
      }
  }

  // The faces (by `find`) of v's angles clockwise from north if v has k >= 2 remaining edges:
  // returns k. Returns 0 for k <= 1 (a single angle: nothing to compare or to merge).
  template <typename Find>
  unsigned angle_faces(const RemovalNeighbourhood& v, Find&& find,
                       std::array<Square, 4>& faces) const {
    const unsigned edges = v.remaining_edges();
    if ((edges & (edges - 1)) == 0) return 0;
    const std::array<Square, 4> corners = around(v.location);
    unsigned angles = 0;
    for (unsigned d = 0; d < 4; ++d)
      if (edges & (1u << d)) faces[angles++] = find(corners[d]);
    return angles;
  }

 private:
  const DisassemblyState& state_;
  std::uint32_t square_cols_;  // cols + 1
  std::size_t count_;
};

// True iff two of the k faces are the same: the location is a cut vertex.
inline bool repeats_a_face(const std::array<CornerSquares::Square, 4>& faces, unsigned k) {
  for (unsigned a = 0; a < k; ++a)
    for (unsigned b = a + 1; b < k; ++b)
      if (faces[a] == faces[b]) return true;
  return false;
}

// Draw every unremoved location at its cell centre and every traversable edge between two of
// them as the segment joining the centres: a plane graph G. The unit squares between four cell
// centres (the (rows+1) x (cols+1) "corner squares", those along the border unbounded) tile the
// plane minus the grid lines; two squares sharing a side lie in the same face of G iff the edge on
// that side is absent. The faces are kept in a union-find (boost::disjoint_sets) over the
// squares, with all border squares in the outer face. Absent edges only ever appear, so faces only
// merge: removing v merges the squares on both sides of each of its remaining edges.
//
// v with k >= 2 remaining edges is a cut vertex of the (connected) G iff two of its k angles (the
// squares between consecutive edges, clockwise) lie in the same face; with k <= 1 it never is.
class PlanarFaceConnectivity {
 public:
  // Throws std::length_error if the grid has 2^32 - 1 corner squares or more.
  explicit PlanarFaceConnectivity(const DisassemblyState& state);
  // Euler's formula for a plane graph with C components, V - E + F = 1 + C, from counters kept up
  // to date: O(1), no search.
  bool unremoved_part_connected() const;
  bool keeps_connected(const RemovalNeighbourhood& candidate);
  void on_removed(const RemovalNeighbourhood& removed);
  void add_statistics(CompileStatistics& statistics) const;

  // For tests: the face (its union-find representative) of the corner square at the top-left
  // corner of cell (row, col); row == rows or col == cols address the last border squares.
  std::uint32_t face_of_square(std::uint32_t row, std::uint32_t col);

 private:
  using Square = CornerSquares::Square;
  unsigned angle_faces(const RemovalNeighbourhood& v, std::array<Square, 4>& faces) {
    return squares_.angle_faces(
        v, [this](Square q) { return faces_.find_set(q); }, faces);
  }
  // Joins the faces of squares a and b (counting faces).
  void merge(Square a, Square b);

  const DisassemblyState& state_;
  CornerSquares squares_;
  std::vector<Square> parent_;
  std::vector<std::uint8_t> rank_;
  boost::disjoint_sets<std::uint8_t*, Square*, boost::find_with_path_halving> faces_;
  // The last location found not to be a cut vertex, with its angle faces (all different), so
  // that removing it right after the check needs no further find: k - 1 links.
  Index checked_location_ = no_index;
  std::array<Square, 4> checked_faces_{};
  unsigned checked_angles_ = 0;
  std::size_t vertices_ = 0;  // unremoved locations
  std::size_t edges_ = 0;     // traversable edges between them
  std::size_t faces_count_ = 0;
  std::uint64_t cut_vertex_tests_ = 0;
  std::uint64_t face_merges_ = 0;
};

// "bfd-planar" in the registry.
std::unique_ptr<Compiler> make_planar_bfd_compiler();

}  // namespace termes::bfd
