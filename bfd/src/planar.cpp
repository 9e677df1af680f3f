// bfd-planar: Alg. 1 (Sec. 6) with the planar face test for cut vertices (fact 6 of docs/compilers.md).
#include "bfd/planar.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace termes::bfd {

CornerSquares::CornerSquares(const DisassemblyState& state)
    : state_(state),
      square_cols_(state.structure().cols() + 1),
      count_((static_cast<std::size_t>(state.structure().rows()) + 1) * square_cols_) {
  if (count_ >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error(fmt::format(
        "planar faces: a {} x {} grid has {} corner squares; at most 2^32 - 2 are supported",
        state.structure().rows(), state.structure().cols(), count_));
}

PlanarFaceConnectivity::PlanarFaceConnectivity(const DisassemblyState& state)
    : state_(state),
      squares_(state),
      parent_(squares_.count()),
      rank_(parent_.size(), 0),
      faces_(rank_.data(), parent_.data()),
      faces_count_(parent_.size()) {
  for (Square q = 0; q < parent_.size(); ++q) parent_[q] = q;
  for (Index v = 0; v < state.structure().cell_count(); ++v)
    vertices_ += state.is_unremoved_location(v);
  squares_.join_initial_faces([this](Square a, Square b) { merge(a, b); }, [this] { ++edges_; });
}

void PlanarFaceConnectivity::merge(Square a, Square b) {
  const Square root_a = faces_.find_set(a), root_b = faces_.find_set(b);
  if (root_a == root_b) return;
  faces_.link(root_a, root_b);
  --faces_count_;
}

bool PlanarFaceConnectivity::unremoved_part_connected() const {
  // V - E + F = 1 + C (Euler), F counting the outer face.
  return state_.is_unremoved_location(state_.structure().start()) &&
         vertices_ + faces_count_ == edges_ + 2;
}

bool PlanarFaceConnectivity::keeps_connected(const RemovalNeighbourhood& candidate) {
  ++cut_vertex_tests_;
  // Found straight into checked_faces_: remembered for on_removed, which usually follows at once.
  const unsigned angles = angle_faces(candidate, checked_faces_);
  checked_angles_ = angles;
  checked_location_ = no_index;
  if (repeats_a_face(checked_faces_, angles)) return false;  // a cut vertex
  // Not a cut vertex (with k <= 1, a leaf or the last location, never one).
  checked_location_ = candidate.location;
  return true;
}

void PlanarFaceConnectivity::on_removed(const RemovalNeighbourhood& removed) {
  // v's k edges disappear, so all its angles become one face: with k <= 1 the squares around v
  // already are one face; with k >= 2 the k angle faces are merged.
  --vertices_;
  edges_ -= direction_count(removed.remaining_edges());
  if (checked_location_ == removed.location) {
    // Found distinct and unchanged since the check: k - 1 links (link looks the roots up once
    // more, one load each).
    for (unsigned a = 1; a < checked_angles_; ++a)
      faces_.link(checked_faces_[0], checked_faces_[a]);
    faces_count_ -= checked_angles_ > 1 ? checked_angles_ - 1 : 0;
    face_merges_ += checked_angles_ > 1 ? checked_angles_ - 1 : 0;
  } else {
    // Not checked just before (or another location was checked since): find the faces again.
    // They need not be distinct (a caller may remove a cut vertex).
    std::array<Square, 4> faces{};
    const unsigned angles = angle_faces(removed, faces);
    for (unsigned a = 1; a < angles; ++a) merge(faces[0], faces[a]);
    face_merges_ += angles > 1 ? angles - 1 : 0;
  }
  checked_location_ = no_index;
}

std::uint32_t PlanarFaceConnectivity::face_of_square(std::uint32_t row, std::uint32_t col) {
  return faces_.find_set(squares_.at(row, col));
}

void PlanarFaceConnectivity::add_statistics(CompileStatistics& statistics) const {
  statistics.extra.emplace_back("cut_vertex_tests", static_cast<double>(cut_vertex_tests_));
  statistics.extra.emplace_back("face_merges", static_cast<double>(face_merges_));
}

std::unique_ptr<Compiler> make_planar_bfd_compiler() {
  return std::make_unique<BreadthFirstDisassemblyCompiler<PlanarFaceConnectivity>>(
      "bfd-planar",
      "breadth-first disassembly (Sec. 6, Alg. 1) with a planar face union-find cut-vertex test; "
      "near-linear, incomplete");
}

}  // namespace termes::bfd
