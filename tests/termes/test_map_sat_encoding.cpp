// The face encoding, checked orientation by orientation against the shared validator: on small
// structures every one of the 2^E orientations of the location graph is given to the solver as
// assumptions. With the start and the exits on the outer face the formula must accept exactly
// the valid maps (facts 7 and 8 of docs/compilers.md, "sat"); otherwise it must accept every
// valid map, and every acyclic orientation it accepts must be valid.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "support/random_structure.hpp"
#include "termes/compilers/exact/map_sat_encoding.hpp"
#include "termes/compilers/exact/sat_solver.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

struct Variant {
  const char* name;
  MapSatEncodingOptions options;
};

std::vector<Variant> variants() {
  MapSatEncodingOptions none, switches, both, large, traversable;
  none.face_switches = false;
  both.face_switches_both_ways = true;
  large.face_switches_on_squares = false;
  traversable.traversable_faces = true;
  return {{"cycles only", none},
          {"switches", switches},
          {"switches both ways", both},
          {"switches on large faces", large},
          {"switches on the traversable subgraph's faces too", traversable}};
}

// Counts (accepted, valid) over all orientations; FAILs with the first disagreement.
std::pair<int, int> check_every_orientation(const Structure& s, const Variant& variant) {
  MapSatEncoding encoding(s, variant.options);
  SatSolver solver(nullptr);
  encoding.write(solver);
  const std::size_t edges = encoding.edges().count();
  REQUIRE(edges <= 16);
  const bool exact = encoding.roles_on_outer_face();
  int accepted = 0, valid = 0;
  for (std::uint32_t bits = 0; bits < (1u << edges); ++bits) {
    std::vector<Literal> assumptions;
    for (std::size_t e = 0; e < edges; ++e)
      assumptions.push_back((bits >> e) & 1u ? static_cast<Literal>(e + 1)
                                             : -static_cast<Literal>(e + 1));
    const bool sat = solver.solve(assumptions) == SatSolver::Outcome::satisfiable;
    const Map map = encoding.decode([&](Literal l) { return ((bits >> (l - 1)) & 1u) != 0; });
    const ValidationReport report = validate_map(s, map);
    accepted += sat;
    valid += report.valid();
    const bool acyclic = report.counts[static_cast<std::size_t>(Property::acyclic)] == 0;
    const bool agree = exact ? sat == report.valid() : (report.valid() ? sat : !sat || !acyclic);
    if (!agree)
      FAIL(fmt::format("{}: the formula {} an orientation the validator finds {} ({}), for\n{}",
                       variant.name, sat ? "accepts" : "refuses", report.summary(),
                       report.valid() ? "" : report.lines(1).front(), format_structure(s)));
  }
  return {accepted, valid};
}

bool location_graph_connected(const Structure& s) {
  std::vector<Index> queue;
  std::vector<std::uint8_t> seen(s.cell_count(), 0);
  queue.push_back(s.start());
  seen[s.start()] = 1;
  for (std::size_t h = 0; h < queue.size(); ++h)
    for (const Direction d : all_directions)
      if (const Index u = s.neighbour(queue[h], d); u != no_index && !seen[u])
        seen[u] = 1, queue.push_back(u);
  return queue.size() == s.location_count();
}

}  // namespace

TEST_CASE("the face encoding accepts exactly the valid maps of a corner of the bundled example",
          "[encoding]") {
  // The example has 24 edges, too many to enumerate; its 3 x 3 top-left part, with the exit
  // raised to 2 so that a map exists, has 12.
  const Structure part = parse_structure("1 1S 2\n1 1 3\n1 1 2E\n", "test");
  for (const Variant& v : variants()) {
    const auto [accepted, valid] = check_every_orientation(part, v);
    CHECK(accepted == valid);
    CHECK(valid > 0);
  }
}

TEST_CASE(
    "the face encoding, every orientation of random small structures with holes and "
    "several exits",
    "[encoding]") {
  // Every orientation of up to 14 edges, through the solver: under the sanitizers, which make
  // CaDiCaL about six times slower, the first 160 structures only.
#ifdef __SANITIZE_ADDRESS__
  constexpr int rounds = 160, at_least_exact = 40, at_least_buildable = 4;
#else
  constexpr int rounds = 400, at_least_exact = 100, at_least_buildable = 15;
#endif
  Random random(31);
  int exact = 0, with_inner_role = 0, buildable = 0;
  for (int round = 0; round < rounds; ++round) {
    const auto rows = static_cast<std::uint32_t>(random.between(2, 4));
    const auto cols = static_cast<std::uint32_t>(random.between(2, 4));
    const Structure s =
        round % 2 == 0 ? termes::testing::random_structure(random, rows, cols, 4)
                       : termes::testing::random_structure_with_several_exits(random, rows, 4, 4);
    const LocationEdges edges(s);
    // Faces need a connected location graph (the sat compiler refuses others before encoding).
    if (edges.count() > 14 || !location_graph_connected(s)) continue;
    bool any_valid = false;
    const std::vector<Variant> all = variants();
    // All variants on every fifth structure; the two that matter most on the others.
    for (std::size_t k = 0; k < all.size(); ++k)
      if (round % 5 == 0 || k < 2) any_valid = check_every_orientation(s, all[k]).second > 0;
    const MapSatEncoding encoding(s);
    (encoding.roles_on_outer_face() ? exact : with_inner_role) += 1;
    buildable += any_valid;
  }
  CHECK(exact > at_least_exact);
  CHECK(with_inner_role > 0);
  CHECK(buildable > at_least_buildable);
}

TEST_CASE(
    "the face encoding with the start off the outer face: 3 x 3 with the start in the "
    "middle",
    "[encoding]") {
  Random random(8);
  int buildable = 0;
  for (int round = 0; round < 60; ++round) {
    Structure s(3, 3);
    for (Index i = 0; i < 9; ++i) s.set_height(i, static_cast<Height>(random.between(1, 2)));
    s.set_start(s.index(1, 1));
    s.add_exit(s.index(2, 2));
    if (round % 2) s.add_exit(s.index(0, 0));
    REQUIRE_FALSE(MapSatEncoding(s).roles_on_outer_face());
    const std::vector<Variant> all = variants();
    buildable += check_every_orientation(s, all[round % all.size()]).second > 0;
  }
  CHECK(buildable > 5);
}

TEST_CASE("with selectors, the local conditions of a location hold only when it is selected",
          "[encoding]") {
  const Structure s = parse_structure("1S 1\n1 1E\n", "test");
  MapSatEncodingOptions options;
  options.face_switches = false;
  options.location_selectors = true;
  MapSatEncoding encoding(s, options);
  SatSolver solver(nullptr);
  encoding.write(solver);
  const Literal start = encoding.selector(s.start());
  const Literal corner = encoding.selector(s.index(0, 1));
  CHECK(encoding.location_of_selector(start) == s.start());
  CHECK(encoding.location_of_selector(1) == no_index);
  // (0,1) pointing at the start violates the start's condition only.
  const Literal into_start = encoding.points(s.index(0, 1), s.start());
  const std::vector<Literal> without{into_start, corner};
  CHECK(solver.solve(without) == SatSolver::Outcome::satisfiable);
  const std::vector<Literal> with{into_start, start};
  CHECK(solver.solve(with) == SatSolver::Outcome::unsatisfiable);
  CHECK(solver.failed(start));
  MapSatEncodingOptions invalid = options;
  invalid.face_switches = true;
  CHECK_THROWS_AS(MapSatEncoding(s, invalid), std::invalid_argument);
}

TEST_CASE("a cycle cut refuses exactly the orientations containing that cycle", "[encoding]") {
  const Structure s = parse_structure("1S 1 1\n1 . 1\n1 1 1E\n", "test");
  const MapSatEncoding encoding(s);
  const std::vector<Index> ring{s.index(0, 1), s.index(0, 2), s.index(1, 2), s.index(2, 2),
                                s.index(2, 1), s.index(2, 0), s.index(1, 0), s.index(0, 0)};
  const std::vector<Literal> cut = encoding.cycle_cut(ring);
  REQUIRE(cut.size() == 8);
  for (std::size_t i = 0; i < ring.size(); ++i)
    CHECK(cut[i] == -encoding.points(ring[i], ring[(i + 1) % ring.size()]));
}

TEST_CASE("face encoding: clauses guarded by the presence of the locations they concern",
          "[sat][encoding]") {
  // A flat 5 x 5 square whose centre may be absent (termes repair --allow-remove): its absence
  // literal switches off Property 2 beside it and the clauses of the four unit squares around
  // it, and nothing else.
  const Structure s =
      parse_structure("1S 1 1 1 1\n1 1 1 1 1\n1 1 1 1 1\n1 1 1 1 1\n1 1 1 1 1E\n", "test");
  MapSatEncodingOptions options;
  options.traversable_ways = false;
  MapSatEncoding encoding(s, options);
  const Index centre = s.index(2, 2);
  int next = encoding.variable_count() + 1;
  const Literal absent = next++;
  std::vector<Literal> absence(s.cell_count(), 0);
  absence[centre] = absent;
  encoding.guard_by_presence(absence, next);
  SatSolver solver(nullptr);
  solver.reserve(next - 1);
  encoding.write(solver);
  const auto solve = [&](std::vector<Literal> assumptions) {
    return solver.solve(assumptions) == SatSolver::Outcome::satisfiable;
  };
  // The unit square north-west of the centre as a directed cycle.
  const Index a = s.index(1, 1), b = s.index(1, 2), c = centre, d = s.index(2, 1);
  const std::vector<Literal> square{encoding.points(a, b), encoding.points(b, c),
                                    encoding.points(c, d), encoding.points(d, a)};
  std::vector<Literal> present_cycle = square, absent_cycle = square;
  present_cycle.push_back(-absent);
  absent_cycle.push_back(absent);
  CHECK_FALSE(solve(present_cycle));
  CHECK(solve(absent_cycle));
  // Property 2 at the centre's west neighbour: from the west and from the centre.
  const Index west = s.index(2, 0);
  const std::vector<Literal> opposite{encoding.points(west, d), encoding.points(centre, d)};
  std::vector<Literal> present_inputs = opposite, absent_inputs = opposite;
  present_inputs.push_back(-absent);
  absent_inputs.push_back(absent);
  CHECK_FALSE(solve(present_inputs));
  CHECK(solve(absent_inputs));
  // A square that does not touch the centre stays a face either way.
  const Index e = s.index(0, 0), f = s.index(0, 1), g = s.index(1, 1), h = s.index(1, 0);
  std::vector<Literal> far{encoding.points(e, f), encoding.points(f, g), encoding.points(g, h),
                           encoding.points(h, e), absent};
  CHECK_FALSE(solve(far));
  // The start and the exits cannot be absent, and the encoding's own traversable ways (which
  // would count edges to absent neighbours) do not combine with absence.
  std::vector<Literal> start_absent(s.cell_count(), 0);
  start_absent[s.start()] = absent;
  MapSatEncoding second(s, options);
  int more = second.variable_count() + 2;
  CHECK_THROWS_AS(second.guard_by_presence(start_absent, more), std::invalid_argument);
  MapSatEncoding third(s);
  CHECK_THROWS_AS(third.guard_by_presence(absence, more), std::invalid_argument);
}
