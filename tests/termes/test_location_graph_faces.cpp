// The faces of the location graph G (and of its traversable subgraph T), traced from the grid's
// rotation system, against an independent oracle: the unit squares between cell centres in a
// union-find, where two squares sharing a side are one face iff the edge on that side is
// absent, and all border squares are the outer face. Plus Euler's formula and the walks' own
// consistency, on nested holes, holes touching the border and one-cell corridors.
#include <catch2/catch.hpp>

#include <map>
#include <numeric>
#include <set>

#include "support/random_structure.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/location_graph_faces.hpp"

using namespace termes;

namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

bool present(const Structure& s, Index a, Index b, bool traversable_only) {
  return s.is_location(a) && s.is_location(b) && (!traversable_only || s.traversable(a, b));
}

// The oracle: square (r, c), 0 <= r <= rows, 0 <= c <= cols, has cell centres (r-1, c-1) ..
// (r, c) at its corners.
struct SquareFaces {
  SquareFaces(const Structure& s, bool traversable_only)
      : cols(s.cols() + 1), classes((s.rows() + 1) * cols) {
    const std::uint32_t rows = s.rows();
    for (std::uint32_t c = 0; c <= s.cols(); ++c)
      classes.unite(at(0, 0), at(0, c)), classes.unite(at(0, 0), at(rows, c));
    for (std::uint32_t r = 0; r <= rows; ++r)
      classes.unite(at(0, 0), at(r, 0)), classes.unite(at(0, 0), at(r, s.cols()));
    for (std::uint32_t r = 0; r < rows; ++r)
      for (std::uint32_t c = 0; c < s.cols(); ++c) {
        const Index v = s.index(r, c);
        // The east edge of v separates squares (r, c+1) and (r+1, c+1); the south edge
        // separates (r+1, c) and (r+1, c+1).
        if (c + 1 < s.cols() && !present(s, v, v + 1, traversable_only))
          classes.unite(at(r, c + 1), at(r + 1, c + 1));
        if (r + 1 < rows && !present(s, v, v + s.cols(), traversable_only))
          classes.unite(at(r + 1, c), at(r + 1, c + 1));
      }
  }
  std::size_t at(std::uint32_t r, std::uint32_t c) const { return r * cols + c; }
  // The square on the right of a dart from `from` to its neighbour `to`.
  std::size_t right_of(const Structure& s, Index from, Index to) {
    const Cell a = s.cell(from), b = s.cell(to);
    if (b.col == a.col + 1) return classes.find(at(a.row + 1, a.col + 1));  // east: south side
    if (a.col == b.col + 1) return classes.find(at(a.row, a.col));          // west: north side
    if (b.row == a.row + 1) return classes.find(at(a.row + 1, a.col));      // south: west side
    return classes.find(at(a.row, a.col + 1));                              // north: east side
  }
  std::size_t outer() { return classes.find(0); }
  std::uint32_t cols;
  UnionFind classes;
};

bool connected(const Structure& s, bool traversable_only) {
  std::vector<Index> queue;
  std::vector<std::uint8_t> seen(s.cell_count(), 0);
  std::size_t locations = 0;
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.is_location(i)) {
      ++locations;
      if (queue.empty()) queue.push_back(i), seen[i] = 1;
    }
  for (std::size_t h = 0; h < queue.size(); ++h)
    for (const Direction d : all_directions) {
      const Index u = s.neighbour(queue[h], d);
      if (u != no_index && !seen[u] && present(s, queue[h], u, traversable_only))
        seen[u] = 1, queue.push_back(u);
    }
  return queue.size() == locations;
}

// Checks the faces of a connected G (or T) against the oracle, Euler and the walks' closure;
// returns the walk lengths by face, sorted.
std::vector<std::size_t> check_faces(const Structure& s, bool traversable_only = false) {
  INFO(format_structure(s) << (traversable_only ? "(traversable subgraph)" : ""));
  REQUIRE(connected(s, traversable_only));
  const LocationEdges edges(s);
  const LocationGraphFaces faces(s, edges, traversable_only);
  std::size_t included_edges = 0;
  for (LocationEdges::Id e = 0; e < edges.count(); ++e)
    included_edges += present(s, edges.first(e), edges.second(e), traversable_only);
  // Euler for a connected plane graph: V - E + F = 2.
  CHECK(s.location_count() + faces.count() == included_edges + 2);

  SquareFaces oracle(s, traversable_only);
  std::map<LocationGraphFaces::Id, std::size_t> class_of_face;
  std::set<std::size_t> classes_seen;
  std::size_t darts = 0;
  std::vector<std::size_t> lengths;
  for (LocationGraphFaces::Id f = 0; f < faces.count(); ++f) {
    const auto walk = faces.walk(f);
    REQUIRE_FALSE(walk.empty());
    lengths.push_back(walk.size());
    darts += walk.size();
    for (std::size_t i = 0; i < walk.size(); ++i) {
      const Dart d = walk[i], next = walk[(i + 1) % walk.size()];
      CHECK(faces.face_on_right_of(d) == f);
      CHECK(faces.head(d) == faces.tail(next));  // a closed walk
      const std::size_t cls = oracle.right_of(s, faces.tail(d), faces.head(d));
      const auto [it, fresh] = class_of_face.emplace(f, cls);
      CHECK(it->second == cls);  // one face, one region of the plane
      if (fresh) {
        CHECK(classes_seen.count(cls) == 0);  // and different faces, different regions
        classes_seen.insert(cls);
      }
    }
  }
  CHECK(darts == 2 * included_edges);  // every dart of an included edge on exactly one walk
  CHECK(class_of_face.at(faces.outer_face()) == oracle.outer());
  std::sort(lengths.begin(), lengths.end());
  return lengths;
}

}  // namespace

TEST_CASE("faces of a flat 3 x 3: four unit squares and the outer face", "[faces]") {
  const Structure s = parse_structure("1S 1 1\n1 1 1\n1 1 1E\n", "test");
  CHECK(check_faces(s) == std::vector<std::size_t>{4, 4, 4, 4, 8});
  const LocationEdges edges(s);
  const LocationGraphFaces faces(s, edges);
  CHECK(on_outer_face(faces, s.start()));
  CHECK_FALSE(on_outer_face(faces, s.index(1, 1)));
  // The walk around a unit square is clockwise: east along the top, then south.
  for (LocationGraphFaces::Id f = 0; f < faces.count(); ++f) {
    if (f == faces.outer_face()) continue;
    const auto walk = faces.walk(f);
    for (std::size_t i = 0; i < 4; ++i)
      if (faces.tail(walk[i]) + 1 == faces.head(walk[i]))                 // going east
        CHECK(faces.head(walk[(i + 1) % 4]) == faces.head(walk[i]) + 3);  // then south
  }
}

TEST_CASE("a single edge and a path: one face, each edge passed both ways", "[faces]") {
  CHECK(check_faces(parse_structure("1S 1E\n", "test")) == std::vector<std::size_t>{2});
  CHECK(check_faces(parse_structure("1S 1 1\n. . 1E\n", "test")) == std::vector<std::size_t>{6});
}

TEST_CASE("a hole makes one face of the eight locations around it", "[faces]") {
  const Structure s = parse_structure("1S 1 1\n1 . 1\n1 1 1E\n", "test");
  CHECK(check_faces(s) == std::vector<std::size_t>{8, 8});
}

TEST_CASE("nested holes: a ring of holes around an island that has a hole of its own", "[faces]") {
  // The island (rows 3-5, cols 3-5, hole at its centre) hangs on the one corridor cell (2,4).
  const Structure s = parse_structure(
      "1S 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1\n"
      "1  1 . . 1 . . 1 1\n"
      "1  1 . 1 1 1 . 1 1\n"
      "1  1 . 1 . 1 . 1 1\n"
      "1  1 . 1 1 1 . 1 1\n"
      "1  1 . . . . . 1 1\n"
      "1  1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1E\n",
      "test");
  const auto lengths = check_faces(s);
  // The island's hole (8 around it), the outer face (32), and the ring of holes: 24 edges
  // around its outside, 8 around the island and the corridor's two edges both ways (36).
  CHECK(std::count(lengths.begin(), lengths.end(), 8u) == 1);
  CHECK(std::count(lengths.begin(), lengths.end(), 32u) == 1);
  CHECK(lengths.back() == 36);
  CHECK(std::count(lengths.begin(), lengths.end(), 4u) == static_cast<long>(lengths.size()) - 3);
}

TEST_CASE("holes touching the border belong to the outer face", "[faces]") {
  const Structure s = parse_structure("1S . 1 1\n1 1 1 .\n. 1 1 1\n1 1 . 1E\n", "test");
  check_faces(s);
  const LocationEdges edges(s);
  const LocationGraphFaces faces(s, edges);
  for (const Index v : {s.index(0, 0), s.index(0, 2), s.index(1, 0), s.index(3, 3)})
    CHECK(on_outer_face(faces, v));
}

TEST_CASE("one-cell corridors: walks pass their edges in both directions", "[faces]") {
  const Structure s = parse_structure(
      "1S 1 1 1 1\n"
      ".  . . . 1\n"
      "1  1 1 . 1\n"
      "1  . 1 1 1\n"
      "1  1 1 . 1E\n",
      "test");
  check_faces(s);
  const LocationEdges edges(s);
  const LocationGraphFaces faces(s, edges);
  std::size_t twice = 0;
  for (LocationEdges::Id e = 0; e < edges.count(); ++e)
    twice +=
        faces.face_on_right_of(forward_dart(e)) == faces.face_on_right_of(reverse(forward_dart(e)));
  // The ten bridges: the corridor (0,0) .. (0,4) .. (3,4), the exit's edge and (3,4) .. (3,2);
  // the eight edges around the hole (3,1) form a cycle.
  CHECK(twice == 10);
}

TEST_CASE(
    "random connected structures: faces of G and of its traversable subgraph agree with "
    "the oracle",
    "[faces]") {
  Random random(17);
  int checked_g = 0, checked_t = 0;
  for (int round = 0; round < 3000; ++round) {
    const auto rows = static_cast<std::uint32_t>(random.between(1, 6));
    const auto cols = static_cast<std::uint32_t>(random.between(2, 7));
    const Structure s =
        termes::testing::random_structure(random, rows, cols, round % 3 == 0 ? 0 : 4);
    if (connected(s, false)) check_faces(s), ++checked_g;
    if (connected(s, true)) check_faces(s, true), ++checked_t;
  }
  CHECK(checked_g > 1000);
  CHECK(checked_t > 300);
}
