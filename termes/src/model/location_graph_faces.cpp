#include "termes/model/location_graph_faces.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace termes {

LocationEdges::LocationEdges(const Structure& s)
    : cols_(s.cols()), east_(s.cell_count(), none), south_(s.cell_count(), none) {
  for_each_in_order(
      s,
      [&](Index a, Direction d, Index) {
        if (first_.size() >= (std::size_t{1} << 31))
          throw std::length_error("the structure has too many neighbouring pairs (2^31 or more)");
        (d == Direction::east ? east_ : south_)[a] = static_cast<Id>(first_.size());
        first_.push_back(a);
      });
}

LocationEdges::Id LocationEdges::toward(Index i, Direction d) const {
  switch (d) {
    case Direction::north:
      return i >= cols_ ? south_[i - cols_] : none;
    case Direction::east:
      return east_[i];
    case Direction::south:
      return south_[i];
    case Direction::west:
      return i % cols_ != 0 ? east_[i - 1] : none;
  }
  return none;
}

namespace {
// The dart leaving v in direction d, whose edge e exists.
Dart dart_from(Direction d, LocationEdges::Id e) {
  return d == Direction::east || d == Direction::south ? forward_dart(e) : reverse(forward_dart(e));
}
}  // namespace

Index LocationGraphFaces::tail(Dart d) const {
  const LocationEdges::Id e = edge_of(d);
  return (d & 1u) ? edges_.second(e) : edges_.first(e);
}

LocationGraphFaces::LocationGraphFaces(const Structure& s, const LocationEdges& edges,
                                       bool traversable_only)
    : edges_(edges) {
  const std::size_t dart_count = 2 * edges.count();
  constexpr Id unset = none - 1;
  face_of_dart_.assign(dart_count, unset);
  const auto included = [&](LocationEdges::Id e) {
    return !traversable_only || s.traversable(edges.first(e), edges.second(e));
  };
  darts_.reserve(dart_count);
  walk_start_.push_back(0);
  // The next dart of the walk after d: at its head v, turn counterclockwise from the direction
  // back to d's tail to the first edge there is (back along d itself at a dead end). With the
  // directions numbered clockwise, counterclockwise is -1 (mod 4).
  const auto next = [&](Dart d) {
    const Index v = head(d);
    // d arrives at v going east/south if it is a forward dart, so its tail lies west/north.
    const bool forward = (d & 1u) == 0;
    const bool horizontal = edges.east(edges.first(edge_of(d))) == edge_of(d);
    Direction back = forward ? (horizontal ? Direction::west : Direction::north)
                             : (horizontal ? Direction::east : Direction::south);
    for (int turn = 0; turn < 4; ++turn) {
      back = static_cast<Direction>((static_cast<unsigned>(back) + 3u) & 3u);
      if (const LocationEdges::Id e = edges.toward(v, back);
          e != LocationEdges::none && included(e))
        return dart_from(back, e);
    }
    return reverse(d);  // unreachable: the edge of d itself is found at the fourth turn
  };
  for (Dart d = 0; d < dart_count; ++d) {
    if (face_of_dart_[d] != unset) continue;
    if (!included(edge_of(d))) {
      face_of_dart_[d] = none;
      continue;
    }
    const auto face = static_cast<Id>(walk_start_.size() - 1);
    for (Dart x = d; face_of_dart_[x] == unset; x = next(x)) {
      face_of_dart_[x] = face;
      darts_.push_back(x);
    }
    walk_start_.push_back(static_cast<std::uint32_t>(darts_.size()));
  }
  // The first location in row-major order has no location north or west of it. Travelling
  // south from it (or east, if it has no south edge), the unbounded region lies on the right.
  const auto first =
      std::find_if(s.heights().begin(), s.heights().end(), [](Height h) { return h != 0; });
  if (first == s.heights().end()) return;
  const auto v = static_cast<Index>(first - s.heights().begin());
  const auto south = edges.south(v), east = edges.east(v);
  if (south != LocationEdges::none && included(south))
    outer_ = face_of_dart_[forward_dart(south)];
  else if (east != LocationEdges::none && included(east))
    outer_ = face_of_dart_[forward_dart(east)];
  else
    outer_ = none;  // the first location has no edge: it is a component of its own
}

bool on_outer_face(const LocationGraphFaces& faces, Index v) {
  if (faces.outer_face() == LocationGraphFaces::none) return false;
  for (const Dart d : faces.walk(faces.outer_face()))
    if (faces.tail(d) == v) return true;
  return false;
}

}  // namespace termes
