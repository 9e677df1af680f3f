// The connectivity tests of Alg. 1 (Sec. 6) against plain breadth-first connectivity: the planar
// face test (fact 6 of docs/compilers.md) and the spanning-tree test on many random removal sequences, and the
// planar faces on small hand-made examples.
#include <vector>

#include <catch2/catch.hpp>

#include "bfd_variants.hpp"
#include "support/structure_text.hpp"

using namespace termes;
using namespace termes::bfd;
using namespace termes::bfd::testing;
using termes::testing::parse;

TEST_CASE(
    "planar and spanning-tree tests agree with breadth-first connectivity on random "
    "removals",
    "[bfd][planar]") {
  Random random(77);
  std::uint64_t comparisons = 0, cut_vertices = 0;
  for (int structure_number = 0; structure_number < 400; ++structure_number) {
    const Structure s = random_structure(random, static_cast<std::uint32_t>(random.between(2, 14)),
                                         static_cast<std::uint32_t>(random.between(2, 14)),
                                         static_cast<Height>(random.between(2, 4)),
                                         static_cast<unsigned>(random.below(30)), 1);
    // Start from the start's component: the tests assume a connected unremoved part.
    DisassemblyState state(s);
    for (const Index v : unreachable_from_start(state)) state.remove(v);
    BreadthFirstConnectivity reference(state);
    PlanarFaceConnectivity planar(state);
    SpanningTreeConnectivity tree(state);
    REQUIRE(reference.unremoved_part_connected());
    REQUIRE(planar.unremoved_part_connected());
    // Ask about random unremoved locations; remove those whose removal keeps connectivity, until
    // only the start is left or the candidates run dry.
    int misses = 0;
    while (state.remaining() > 1 && misses < 200) {
      const Index v = static_cast<Index>(random.below(s.cell_count()));
      if (!state.is_unremoved_location(v) || v == s.start()) continue;
      const bool expected = reference.keeps_connected(neighbourhood(state, v));
      INFO("structure:\n"
           << format_structure(s) << "asking about " << format_cell(s, v) << " after "
           << state.removed_count() << " removals");
      REQUIRE(planar.keeps_connected(neighbourhood(state, v)) == expected);
      REQUIRE(tree.keeps_connected(neighbourhood(state, v)) == expected);
      ++comparisons;
      if (!expected) {
        ++cut_vertices, ++misses;
        continue;
      }
      // Sometimes ask about another location in between, so the tree's kept full-check result
      // does not belong to the removed location and the lazy rebuild is exercised.
      if (random.below(4) == 0) {
        const Index w = static_cast<Index>(random.below(s.cell_count()));
        if (state.is_unremoved_location(w) && w != s.start() && w != v)
          REQUIRE(tree.keeps_connected(neighbourhood(state, w)) ==
                  reference.keeps_connected(neighbourhood(state, w)));
      }
      state.remove(v);
      reference.on_removed(neighbourhood(state, v));
      planar.on_removed(neighbourhood(state, v));
      tree.on_removed(neighbourhood(state, v));
      REQUIRE(planar.unremoved_part_connected());  // Euler's formula, kept up to date
      misses = 0;
    }
  }
  CHECK(comparisons > 50000);
  CHECK(cut_vertices > 5000);
}

TEST_CASE("planar faces: a ring around a hole has an inner face", "[bfd][planar]") {
  // 0 1 2
  // 3 . 5     the ring 0-1-2-5-8-7-6-3 encloses the hole's four squares
  // 6 7 8
  const Structure s = parse("1S 1 1\n1 . 1\n1 1 1E\n");
  DisassemblyState state(s);
  PlanarFaceConnectivity planar(state);
  const std::uint32_t outer = planar.face_of_square(0, 0);
  using Square = std::pair<std::uint32_t, std::uint32_t>;
  for (const auto& [r, c] : {Square{1, 1}, Square{1, 2}, Square{2, 1}, Square{2, 2}}) {
    CHECK(planar.face_of_square(r, c) != outer);
    CHECK(planar.face_of_square(r, c) == planar.face_of_square(1, 1));
  }
  CHECK(planar.face_of_square(3, 3) == outer);
  // On a cycle nothing is a cut vertex: each ring location has one angle inside, one outside.
  for (const Index v : {1u, 2u, 3u, 5u, 6u, 7u, 8u})
    CHECK(planar.keeps_connected(neighbourhood(state, v)));
  // Removing 8 opens the ring into a path: the inner face joins the outer one, and the path's
  // inner locations become cut vertices.
  state.remove(8);
  planar.on_removed(neighbourhood(state, 8));
  // (The outer face's representative may have changed.)
  CHECK(planar.face_of_square(1, 1) == planar.face_of_square(0, 0));
  CHECK_FALSE(planar.keeps_connected(neighbourhood(state, 1)));
  CHECK_FALSE(planar.keeps_connected(neighbourhood(state, 3)));
  CHECK(planar.keeps_connected(neighbourhood(state, 5)));  // an end of the path
  CHECK(planar.keeps_connected(neighbourhood(state, 7)));
}

TEST_CASE("planar faces: steep edges are absent, so a bridge location is a cut vertex",
          "[bfd][planar]") {
  // 1S 1 3      1-2 is steep; 4 is the only link between the left column and 2, 5.
  // 1  2 3
  // 1  1 3E     7-8 is steep
  const Structure s = parse("1S 1 3\n1 2 3\n1 1 3E\n");
  DisassemblyState state(s);
  PlanarFaceConnectivity planar(state);
  BreadthFirstConnectivity reference(state);
  CHECK_FALSE(reference.keeps_connected(neighbourhood(state, 4)));
  CHECK_FALSE(planar.keeps_connected(neighbourhood(state, 4)));
  for (const Index v : {1u, 2u, 3u, 5u, 6u, 7u, 8u})
    CHECK(planar.keeps_connected(neighbourhood(state, v)) ==
          reference.keeps_connected(neighbourhood(state, v)));
}

TEST_CASE("planar faces: Euler's formula tells a disconnected unremoved part", "[bfd][planar]") {
  // 1S 1 3 3E   two components; 1S 1 / 3 3E, and the ring of the first example with a hole.
  // 1  1 3 3
  const Structure split = parse("1S 1 3 3E\n1 1 3 3\n");
  const Structure ring = parse("1S 1 1\n1 . 1\n1 1 1E\n");
  for (const Structure* s : {&split, &ring}) {
    DisassemblyState state(*s);
    PlanarFaceConnectivity planar(state);
    BreadthFirstConnectivity reference(state);
    SpanningTreeConnectivity tree(state);
    const bool connected = s == &ring;
    CHECK(planar.unremoved_part_connected() == connected);
    CHECK(reference.unremoved_part_connected() == connected);
    CHECK(tree.unremoved_part_connected() == connected);
  }
}

TEST_CASE("spanning tree: leaves need no full check", "[bfd][tree]") {
  // A flat 1 x 4 row: the tree from the start (0,0) is the path, (0,3) its only leaf.
  const Structure s = parse("1S 1 1 1E\n");
  DisassemblyState state(s);
  SpanningTreeConnectivity tree(state);
  CHECK(tree.is_leaf(3));
  CHECK_FALSE(tree.is_leaf(2));
  CHECK(tree.keeps_connected(neighbourhood(state, 3)));
  CHECK_FALSE(tree.keeps_connected(neighbourhood(state, 2)));
  CompileStatistics statistics;
  tree.add_statistics(statistics);
  const auto value = [&statistics](const std::string& key) {
    for (const auto& [k, v] : statistics.extra)
      if (k == key) return v;
    return -1.0;
  };
  CHECK(value("leaf_checks") == 1);
  CHECK(value("full_checks") == 1);
  CHECK(value("trees_built") == 1);
  state.remove(3);
  tree.on_removed(neighbourhood(state, 3));
  CHECK(tree.is_leaf(2));  // its parent became a leaf without a rebuild
  CompileStatistics after;
  tree.add_statistics(after);
  CHECK(after.extra[2].second == 1);  // trees_built
}
