// Certificates of unbuildability: each kind on a hand-made case, and soundness against an
// exhaustive search (a certificate is never found on a buildable structure).
#include <catch2/catch.hpp>

#include "support/brute_force.hpp"
#include "support/structure_text.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"
#include "termes/model/validator.hpp"

using namespace termes;
using termes::testing::brute_force_map;
using termes::testing::parse;

TEST_CASE("disconnected: a location no traversable step reaches", "[certificates]") {
  const Structure s = parse("1S 1 1\n1 3 1\n1 1 1E\n");
  const auto c = check_connected(s);
  REQUIRE(c);
  CHECK(c->kind == CertificateKind::disconnected);
  CHECK(c->locations.front() == s.index(1, 1));
  CHECK(find_unbuildability_certificate(s)->kind == CertificateKind::disconnected);
}

TEST_CASE("an exit between two locations, and two neighbouring exits", "[certificates]") {
  const Structure between = parse("1S 1 1\n1 1E 1\n1 1 1\n");
  const auto c = check_exits(between);
  REQUIRE(c);
  CHECK(c->kind == CertificateKind::exit_between_neighbours);
  CHECK(c->locations.front() == between.index(1, 1));
  const Structure neighbours = parse("1S 1 1E\n1 1 1E\n");
  REQUIRE(check_exits(neighbours));
  CHECK(check_exits(neighbours)->kind == CertificateKind::adjacent_exits);
  CHECK_FALSE(check_exits(parse("1S 1 1\n1 1 1\n1 1 1E\n")));
}

TEST_CASE("a cut vertex of the traversable graph with the start joined to the exits",
          "[certificates]") {
  // (1,1) is the only way into the dead end (1,2)-(0,2).
  const Structure s = parse("1S 1 3\n1 2 3\n1 1 1E\n");
  REQUIRE_FALSE(check_connected(s));
  const auto c = check_biconnected(s);
  REQUIRE(c);
  CHECK(c->kind == CertificateKind::cut_vertex);
  CHECK(c->locations.front() == s.index(1, 1));
  CHECK_THAT(c->reason, Catch::Contains("(1,1) is a cut vertex"));
  // A corridor from start to exit is fine: the start-exit edge closes the cycle.
  CHECK_FALSE(check_biconnected(parse("1S 1 1 1E\n")));
}

TEST_CASE("forced opposing inputs: the ramp of a raft", "[certificates]") {
  const Structure s = parse(
      "1S 1 1 1 1\n"
      "1  1 1 2 1\n"
      "1  1 3 3 3\n"
      "1  1 3 3 3\n"
      "1  1 3 3 3E\n");
  CHECK_FALSE(check_exits(s));
  CHECK_FALSE(check_connected(s));
  CHECK_FALSE(check_biconnected(s));
  const auto c = check_forced_opposing_inputs(s);
  REQUIRE(c);
  CHECK(c->kind == CertificateKind::forced_opposing_inputs);
  CHECK(c->locations.front() == s.index(1, 3));
  CHECK_FALSE(brute_force_map(s));
}

TEST_CASE("the bundled example has no certificate (it is buildable)", "[certificates]") {
  const Structure s = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/developers.txt");
  CHECK_FALSE(find_unbuildability_certificate(s));
}

TEST_CASE("certificates are sound: exhaustively on 3 x 3 heights 1..3, start (0,0), exit (2,2)",
          "[certificates][exhaustive]") {
  int certified = 0, unbuildable = 0;
  for (int code = 0; code < 19683; ++code) {  // 3^9 height assignments
    Structure s(3, 3);
    int rest = code;
    for (Index i = 0; i < 9; ++i, rest /= 3) s.set_height(i, static_cast<Height>(1 + rest % 3));
    s.set_start(0);
    s.add_exit(8);
    const auto certificate = find_unbuildability_certificate(s);
    const auto map = brute_force_map(s);
    if (map) {
      INFO(format_structure(s));
      REQUIRE(validate_map(s, *map).valid());
      REQUIRE_FALSE(certificate);
    }
    certified += certificate.has_value();
    unbuildable += !map;
  }
  // The certificates catch most, but not necessarily all, unbuildable structures.
  CHECK(certified > 0);
  CHECK(certified <= unbuildable);
}

TEST_CASE("certificates are sound on random small structures with holes and several exits",
          "[certificates]") {
  Random random(7);
  int certified = 0;
  for (int round = 0; round < 4000; ++round) {
    const std::uint32_t rows = 2 + static_cast<std::uint32_t>(random.below(3));
    const std::uint32_t cols = 2 + static_cast<std::uint32_t>(random.below(3));
    Structure s(rows, cols);
    for (Index i = 0; i < s.cell_count(); ++i)
      s.set_height(i, random.below(7) == 0 ? 0 : static_cast<Height>(1 + random.below(3)));
    std::vector<Index> locations;
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) locations.push_back(i);
    if (locations.size() < 2) continue;
    s.set_start(locations[random.below(locations.size())]);
    for (int k = 0; k < 1 + static_cast<int>(random.below(2)); ++k) {
      const Index e = locations[random.below(locations.size())];
      if (!s.is_start(e)) s.add_exit(e);
    }
    if (s.exits().empty()) continue;
    const auto certificate = find_unbuildability_certificate(s);
    const auto map = brute_force_map(s);
    INFO(format_structure(s) << (certificate ? certificate->reason : ""));
    if (map) CHECK_FALSE(certificate);
    certified += certificate.has_value();
  }
  CHECK(certified > 100);
}

TEST_CASE("a sinkless ring: a keep in a moat reached by bridges to the sides of its ring",
          "[certificates][ring]") {
  // The keep's outer ring runs straight along its sides (no location there may receive from
  // both ring neighbours) and its corners have no other neighbour: it would be a directed
  // cycle. The two bridges join it in the middle of two sides, so no cut vertex betrays it.
  const Structure moat = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/moat.txt");
  CHECK_FALSE(check_exits(moat));
  CHECK_FALSE(check_connected(moat));
  CHECK_FALSE(check_biconnected(moat));
  const auto c = check_sinkless_rings(moat);
  REQUIRE(c);
  CHECK(c->kind == CertificateKind::sinkless_ring);
  INFO(c->reason);
  // The ring found is a closed walk of neighbours, through no exit.
  REQUIRE(c->locations.size() >= 4);
  for (std::size_t i = 0; i < c->locations.size(); ++i) {
    const Index a = c->locations[i], b = c->locations[(i + 1) % c->locations.size()];
    CHECK_FALSE(moat.is_exit(a));
    const Cell x = moat.cell(a), y = moat.cell(b);
    CHECK((x.row > y.row ? x.row - y.row : y.row - x.row) +
              (x.col > y.col ? x.col - y.col : y.col - x.col) ==
          1);
  }
  CHECK_THAT(c->reason, Catch::Contains("ring") && Catch::Contains("corner"));
  CHECK(find_unbuildability_certificate(moat)->kind == CertificateKind::sinkless_ring);
  // A bridge to a corner of the keep gives that corner a way out: no certificate, and a map.
  const Structure bridged = parse(
      "1S 1 1 1 1 1 1\n"
      "1  . . 1 . . 1\n"
      "1  . 1 1 1 . 1\n"
      "1  . 1 1 1 1 1\n"
      "1  . 1 1 1 . 1\n"
      "1  . 1 . . . 1\n"
      "1  1 1 1 1 1 1E\n");
  CHECK_FALSE(check_sinkless_rings(bridged));
  const auto map = brute_force_map(bridged);
  REQUIRE(map);
  CHECK(validate_map(bridged, *map).valid());
}

TEST_CASE("sinkless rings are sound: never found where the oracle builds a map",
          "[certificates][ring]") {
  Random random(27);
  int rings = 0, buildable = 0;
  for (int round = 0; round < 8000; ++round) {
    const std::uint32_t rows = 3 + static_cast<std::uint32_t>(random.below(3));
    const std::uint32_t cols = 3 + static_cast<std::uint32_t>(random.below(3));
    Structure s(rows, cols);
    for (Index i = 0; i < s.cell_count(); ++i)
      s.set_height(i, random.below(6) == 0 ? 0 : static_cast<Height>(1 + random.below(4) / 3));
    std::vector<Index> locations;
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) locations.push_back(i);
    if (locations.size() < 4 || locations.size() > 22) continue;
    s.set_start(locations[random.below(locations.size())]);
    for (int k = 0; k < 1 + static_cast<int>(random.below(3)); ++k) {
      const Index e = locations[random.below(locations.size())];
      if (!s.is_start(e) && !s.between_two_neighbours(e)) s.add_exit(e);
    }
    if (s.exits().empty() || check_exits(s)) continue;
    const auto ring = check_sinkless_rings(s);
    const auto map = brute_force_map(s);
    INFO(format_structure(s) << (ring ? ring->reason : ""));
    if (map) {
      CHECK_FALSE(ring);
      ++buildable;
    }
    rings += ring.has_value();
  }
  CHECK(rings > 100);
  CHECK(buildable > 800);
}
