// The generator families of Fig. 4: determinism, shapes, and their proofs (a valid witness map,
// or a certificate of unbuildability).
#include <catch2/catch.hpp>

#include "support/brute_force.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

TEST_CASE("families are named as in docs/compilers.md", "[generators]") {
  for (const Family f : all_families) CHECK(family_from_string(to_string(f)) == f);
  CHECK(family_from_string("random-buildable") == Family::random_buildable);
  CHECK_FALSE(family_from_string("flats"));
}

TEST_CASE("generation is deterministic for a seed and varies with it", "[generators]") {
  for (const Family f : all_families) {
    const GeneratedStructure a = generate(f, {16, 5, 7});
    const GeneratedStructure b = generate(f, {16, 5, 7});
    CHECK(a.structure == b.structure);
    CHECK(a.witness == b.witness);
  }
  CHECK_FALSE(generate(Family::random_buildable, {16, 1, 7}).structure ==
              generate(Family::random_buildable, {16, 2, 7}).structure);
  CHECK_FALSE(generate(Family::random_unbuildable, {16, 1, 7}).structure ==
              generate(Family::random_unbuildable, {16, 2, 7}).structure);
}

TEST_CASE("flat: n x n at height 1 with the start and exit in opposite corners", "[generators]") {
  const GeneratedStructure g = generate(Family::flat, {5, 1, 7});
  const Structure& s = g.structure;
  CHECK(s.location_count() == 25);
  CHECK(s.brick_count() == 25);
  CHECK(s.start() == s.index(0, 0));
  CHECK(s.exits() == std::vector<Index>{s.index(4, 4)});
  REQUIRE(g.witness);
  CHECK(validate_map(s, *g.witness).valid());
}

TEST_CASE("random families keep heights in 1..max_height and fill the square", "[generators]") {
  for (const Family f : {Family::random_buildable, Family::random_unbuildable})
    for (const Height h : {3u, 5u, 7u, 12u})
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const GeneratedStructure g = generate(f, {24, seed, h});
        const Structure& s = g.structure;
        CHECK(s.location_count() == 24 * 24);
        Height low = h, high = 1;
        for (const Height x : s.heights()) low = std::min(low, x), high = std::max(high, x);
        CHECK(low >= 1);
        CHECK(high <= h);
        CHECK(high > low);  // not flat
        CHECK(s.exits().size() == 1);
      }
}

TEST_CASE("random-unbuildable: small grids with max height 3 terminate with a proof",
          "[generators]") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const GeneratedStructure g = generate(Family::random_unbuildable, {5, seed, 3});
    CHECK(find_unbuildability_certificate(g.structure));
  }
}

TEST_CASE("random-buildable: the witness is valid and steep edges do occur", "[generators]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const GeneratedStructure g = generate(Family::random_buildable, {30, seed, 7});
    REQUIRE(g.witness);
    CHECK(validate_map(g.structure, *g.witness).valid());
    CHECK_FALSE(find_unbuildability_certificate(g.structure));
    std::size_t steep = 0;
    for_each_adjacent_pair(g.structure,
                           [&](Index a, Index b) { steep += !g.structure.traversable(a, b); });
    CHECK(steep > 0);
  }
}

TEST_CASE("random-unbuildable: a certificate, mostly a cut vertex in a connected structure",
          "[generators]") {
  int cut_vertices = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GeneratedStructure g = generate(Family::random_unbuildable, {20, seed, 7});
    CHECK_FALSE(g.witness);
    CHECK_FALSE(g.unbuildable_reason.empty());
    const auto certificate = find_unbuildability_certificate(g.structure);
    REQUIRE(certificate);
    CHECK(certificate->reason == g.unbuildable_reason);
    cut_vertices += certificate->kind == CertificateKind::cut_vertex;
  }
  CHECK(cut_vertices >= 15);
}

TEST_CASE("rafts pass the cheap checks and fail Property 2 at the ramp", "[generators]") {
  for (std::uint32_t n = minimum_size(Family::rafts); n <= 42; ++n) {
    INFO("n = " << n);
    const GeneratedStructure g = generate(Family::rafts, {n, 1, 7});
    const Structure& s = g.structure;
    CHECK_FALSE(check_exits(s));
    CHECK_FALSE(check_connected(s));
    CHECK_FALSE(check_biconnected(s));
    const auto c = check_forced_opposing_inputs(s);
    REQUIRE(c);
    CHECK(s.height(c->locations.front()) == 2);  // the ramp
    // From two rafts on (n >= 12) a raft's rim is a ring that cannot be built either: its sides
    // are straight, its corners stand above the ground, so none of its locations can receive
    // from both rim neighbours. That certificate comes first and is the family's reason; the
    // single raft of a smaller grid holds the exit on its rim.
    const auto rim = check_sinkless_rings(s);
    CHECK(rim.has_value() == (n >= 12));
    if (rim) {
      for (const Index v : rim->locations) CHECK(s.height(v) == 3);
      CHECK(rim->reason == g.unbuildable_reason);
    } else {
      CHECK(c->reason == g.unbuildable_reason);
    }
    CHECK(s.exits() == std::vector<Index>{s.index(n - 1, n - 1)});
  }
}

TEST_CASE("the smallest rafts are unbuildable by exhaustive search", "[generators][exhaustive]") {
  const GeneratedStructure g = generate(Family::rafts, {5, 1, 7});
  CHECK_FALSE(termes::testing::brute_force_map(g.structure));
}

TEST_CASE("sizes below a family's minimum are refused with a message", "[generators]") {
  CHECK_THROWS_WITH(generate(Family::rafts, {4, 1, 7}), Catch::Contains("at least 5"));
  CHECK_THROWS_AS(generate(Family::flat, {1, 1, 7}), std::invalid_argument);
  CHECK_THROWS_WITH(generate(Family::random_buildable, {10, 1, 2}), Catch::Contains("max-height"));
}

namespace {
GeneratorOptions terrain(std::uint32_t size, std::uint64_t seed, double holes,
                         std::uint32_t exits = 1, Height max_height = 7) {
  GeneratorOptions o;
  o.size = size;
  o.seed = seed;
  o.holes = holes;
  o.exits = exits;
  o.max_height = max_height;
  return o;
}
unsigned traversable_neighbours(const Structure& s, Index v) {
  unsigned k = 0;
  for (const Direction d : all_directions)
    if (const Index u = s.neighbour(v, d); u != no_index && s.traversable(u, v)) ++k;
  return k;
}
}  // namespace

TEST_CASE(
    "terrain: holes and cliffs, every location with two traversable neighbours, connected "
    "and without cut vertices",
    "[generators][terrain]") {
  for (const double holes : {0.0, 0.03, 0.125, 0.3})
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const GeneratedStructure g = generate(Family::terrain, terrain(40, seed, holes));
      const Structure& s = g.structure;
      INFO("holes " << holes << " seed " << seed << "\n" << format_structure(s));
      CHECK_FALSE(g.witness);
      CHECK(g.unbuildable_reason.empty());
      CHECK(s.start() == s.index(0, 0));
      CHECK(s.exits() == std::vector<Index>{s.index(39, 39)});
      std::size_t missing = 0, steep = 0;
      Height high = 0;
      for (Index v = 0; v < s.cell_count(); ++v) {
        if (!s.is_location(v)) {
          ++missing;
          continue;
        }
        high = std::max(high, s.height(v));
        CHECK(traversable_neighbours(s, v) >= 2);
      }
      for_each_adjacent_pair(s, [&](Index a, Index b) { steep += !s.traversable(a, b); });
      CHECK(high <= 7);
      CHECK_FALSE(check_connected(s));
      CHECK_FALSE(check_biconnected(s));
      if (holes == 0) {
        CHECK(missing == 0);
        CHECK(steep == 0);
      } else {
        CHECK(missing > 0);
        CHECK(steep > 0);
      }
    }
}

TEST_CASE("terrain: deterministic, varied by the seed and the density", "[generators][terrain]") {
  CHECK(generate(Family::terrain, terrain(30, 3, 0.1)).structure ==
        generate(Family::terrain, terrain(30, 3, 0.1)).structure);
  CHECK_FALSE(generate(Family::terrain, terrain(30, 3, 0.1)).structure ==
              generate(Family::terrain, terrain(30, 4, 0.1)).structure);
  CHECK_FALSE(generate(Family::terrain, terrain(30, 3, 0.1)).structure ==
              generate(Family::terrain, terrain(30, 3, 0.05)).structure);
}

TEST_CASE("terrain: several exits on the outer boundary, none between two neighbours",
          "[generators][terrain]") {
  for (const std::uint32_t k : {2u, 3u, 5u, 8u}) {
    const Structure s = generate(Family::terrain, terrain(30, 1, 0.05, k)).structure;
    INFO(k << " exits\n" << format_structure(s));
    CHECK(s.exits().size() == k);
    CHECK(s.is_exit(s.index(29, 29)));
    for (const Index e : s.exits()) {
      const Cell c = s.cell(e);
      CHECK((c.row == 0 || c.col == 0 || c.row == 29 || c.col == 29));
      CHECK_FALSE(s.between_two_neighbours(e));
      for (const Direction d : all_directions)
        if (const Index u = s.neighbour(e, d); u != no_index) CHECK_FALSE(s.is_exit(u));
    }
    CHECK_FALSE(check_exits(s));
  }
}

TEST_CASE("terrain: bad options are refused with what was expected", "[generators][terrain]") {
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(3, 1, 0.1)), Catch::Contains("--size"));
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(20, 1, 0.6)), Catch::Contains("--holes"));
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(20, 1, -0.1)), Catch::Contains("--holes"));
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(20, 1, 0.1, 0)), Catch::Contains("--exits"));
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(20, 1, 0.1, 19)), Catch::Contains("--exits"));
  CHECK_THROWS_WITH(generate(Family::terrain, terrain(20, 1, 0.1, 1, 2)),
                    Catch::Contains("--max-height"));
}
