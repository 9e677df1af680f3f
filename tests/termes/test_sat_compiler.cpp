// `sat`: verdicts against the exhaustive oracle (also in tests/bfd/test_exact.cpp, on the 3 x 3
// class), lazy cycle cuts where the start is off the outer face, limits, parameters, and the
// explanation of unbuildability by a set of conflicting locations, checked by brute force over
// every orientation.
#include <catch2/catch.hpp>

#include <set>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "support/brute_force.hpp"
#include "support/random_structure.hpp"
#include "termes/compilers/csp_models/dynamic_topological_order.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/compilers/exact/sat_compiler.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/location_graph_faces.hpp"

using namespace termes;
using termes::testing::brute_force_map;

namespace {

const Compiler& sat() { return *builtin_compilers().find("sat"); }

double extra(const CompileResult& r, const std::string& key) {
  for (const auto& [k, v] : r.statistics.extra)
    if (k == key) return v;
  return -1;
}

// Independent of the encoding: does some orientation of the location graph satisfy Property 2,
// the start and exit roles and the traversable way in and out at every location of `subset`,
// and have no directed cycle? Enumerates all 2^E orientations (E <= 20).
bool subset_satisfiable_by_enumeration(const Structure& s, const std::vector<Index>& subset) {
  std::vector<std::pair<Index, Index>> edges;
  for_each_adjacent_pair(s, [&](Index a, Index b) { edges.emplace_back(a, b); });
  REQUIRE(edges.size() <= 20);
  std::vector<std::uint8_t> in_subset(s.cell_count(), 0);
  for (const Index v : subset) in_subset[v] = 1;
  for (std::uint32_t bits = 0; bits < (1u << edges.size()); ++bits) {
    Map map(s);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto [a, b] = edges[e];
      if ((bits >> e) & 1u)
        map.set_edge(a, b);
      else
        map.set_edge(b, a);
    }
    bool ok = true;
    for (Index v = 0; v < s.cell_count() && ok; ++v) {
      if (!in_subset[v]) continue;
      bool in_traversable = false, out_traversable = false, any_in = false, any_out = false;
      DirectionMask incoming = 0;
      for (const Direction d : all_directions) {
        const Index u = s.neighbour(v, d);
        if (u == no_index) continue;
        const bool in = map.points(u, v);
        (in ? any_in : any_out) = true;
        if (in) incoming |= direction_bit(d);
        if (s.traversable(u, v)) (in ? in_traversable : out_traversable) = true;
      }
      const auto both = [&](Direction a, Direction b) {
        return (incoming & direction_bit(a)) && (incoming & direction_bit(b));
      };
      ok = !both(Direction::west, Direction::east) && !both(Direction::north, Direction::south) &&
           (s.is_start(v) ? !any_in : in_traversable) &&
           (s.is_exit(v) ? !any_out : out_traversable);
    }
    if (!ok) continue;
    // Acyclic: Kahn's algorithm on the whole orientation.
    std::vector<int> indegree(s.cell_count(), 0);
    for (const auto& [a, b] : edges) ++indegree[map.points(a, b) ? b : a];
    std::vector<Index> ready;
    for (Index v = 0; v < s.cell_count(); ++v)
      if (s.is_location(v) && indegree[v] == 0) ready.push_back(v);
    std::size_t ordered = 0;
    while (!ready.empty()) {
      const Index v = ready.back();
      ready.pop_back();
      ++ordered;
      for (const Direction d : all_directions)
        if (const Index u = s.neighbour(v, d);
            u != no_index && map.points(v, u) && --indegree[u] == 0)
          ready.push_back(u);
    }
    if (ordered == s.location_count()) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("sat is registered, complete, and describes its parameters", "[sat]") {
  CHECK(sat().is_complete());
  CHECK(sat().declared_options().size() >= 3);
  const Structure s = parse_structure("1S 1\n1 1E\n", "test");
  CompileOptions options;
  options.parameters = {{"no-such", "1"}};
  CHECK_THROWS_WITH(run_compiler(sat(), s, options), Catch::Contains("no parameter 'no-such'"));
  options.parameters = {{"phases", "sideways"}};
  CHECK_THROWS_WITH(run_compiler(sat(), s, options), Catch::Contains("unknown value 'sideways'"));
  options.parameters = {{"cadical", "elim=x"}};
  CHECK_THROWS_WITH(run_compiler(sat(), s, options), Catch::Contains("not a CaDiCaL option"));
  options.parameters = {{"cadical", "elim=0,probe=0"},
                        {"implied", "both-ways"},
                        {"phases", "none"},
                        {"configuration", "unsat"}};
  CHECK(run_compiler(sat(), s, options).status == CompileStatus::map);
}

TEST_CASE("sat compiles the bundled example, on which Alg. 1 gets stuck", "[sat]") {
  const Structure s = parse_structure("1 1S 2 2E\n1 1 3 3\n1 1 1 3\n2 1 1 2\n", "test");
  const CompileResult r = run_compiler(sat(), s);  // run_compiler validates the map
  CHECK(r.status == CompileStatus::map);
  CHECK(extra(r, "cycle_cuts") == 0);  // start and exit on the outer face: no cut needed
}

TEST_CASE("sat agrees with the oracle with the start off the outer face, cutting cycles lazily",
          "[sat]") {
  Random random(4);
  int cut = 0, compared = 0;
  for (int round = 0; round < 1500; ++round) {
    Structure s = termes::testing::random_structure(random, 4, 4, 7);
    const LocationEdges edges(s);
    const LocationGraphFaces faces(s, edges);
    for (Index v = 0; v < s.cell_count(); ++v)
      if (s.is_location(v) && !s.is_exit(v) && !on_outer_face(faces, v)) {
        s.set_start(v);
        break;
      }
    if (on_outer_face(faces, s.start())) continue;
    const CompileResult r = run_compiler(sat(), s);
    const bool buildable = brute_force_map(s).has_value();
    INFO(format_structure(s));
    CHECK(r.status == (buildable ? CompileStatus::map : CompileStatus::unbuildable));
    cut += extra(r, "cycle_cuts") > 0;
    ++compared;
  }
  CHECK(compared > 500);
  CHECK(cut > 0);  // the fallback was needed, and it kept the verdicts right
}

TEST_CASE("sat decides terrain with holes and cliffs, both ways", "[sat][terrain]") {
  int maps = 0, unbuildable = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    GeneratorOptions options;
    options.size = 30;
    options.seed = seed;
    options.holes = 0.1;
    const Structure s = generate(Family::terrain, options).structure;
    CompileOptions quick;
    quick.parameters.emplace("explain-seconds", "0");
    const CompileResult r = run_compiler(sat(), s, quick);
    REQUIRE(r.status != CompileStatus::undecided);
    (r.status == CompileStatus::map ? maps : unbuildable) += 1;
  }
  CHECK(maps > 0);
  CHECK(unbuildable > 0);
}

namespace {

// A bay: a raised 3 x 3 block reached by a two-cell ramp from the north, beside the bottom border
// of an n x n square of height 2 (start in the north-west corner, exit in the south-east one).
// Robots would have to enter and leave it on the same side: no map exists, and no certificate
// says so.
Structure bay_beside_the_border(std::uint32_t n) {
  std::string text;
  for (std::uint32_t r = 0; r < n; ++r) {
    for (std::uint32_t c = 0; c < n; ++c) {
      int h = 2;
      if (r >= n - 4 && r <= n - 2 && c >= 20 && c <= 22) h = 4;
      if (r == n - 5 && (c == 20 || c == 21)) h = 3;
      text += fmt::format("{}{} ", h, r == 0 && c == 0 ? "S" : r == n - 1 && c == n - 1 ? "E" : "");
    }
    text += '\n';
  }
  return parse_structure(text, "bay");
}

}  // namespace

TEST_CASE("the compile seed reaches the SAT solver, and the verdict does not depend on it",
          "[sat][terrain]") {
  // A bay in a 40 x 40 square: without the start-rectangle clauses (which refute it at once) about
  // 21,000 conflicts to prove it unbuildable, enough for CaDiCaL's random choices (seeded by
  // CompileOptions::seed) to change the search.
  const Structure s = bay_beside_the_border(40);
  std::set<std::uint64_t> conflict_counts;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO(seed);
    CompileOptions options;
    options.parameters.emplace("explain-seconds", "0");
    options.parameters.emplace("rectangles", "off");
    options.seed = seed;
    const CompileResult r = run_compiler(sat(), s, options);
    CHECK(r.status == CompileStatus::unbuildable);
    conflict_counts.insert(r.statistics.nodes);
    // The same seed, the same search.
    CHECK(run_compiler(sat(), s, options).statistics.nodes == r.statistics.nodes);
  }
  CHECK(conflict_counts.size() > 1);
}

TEST_CASE("the start-rectangle clauses refute a bay far from the start by propagation", "[sat]") {
  // The bay's door forces a location that points back toward the start along both sides of its
  // rectangle with the start; the clause for that corner refutes it at once, where the solver
  // otherwise reasons across the whole rectangle, more the farther the bay lies.
  for (const std::uint32_t n : {30u, 60u}) {
    const Structure s = bay_beside_the_border(n);
    REQUIRE_FALSE(find_unbuildability_certificate(s));
    // At once, later (the default: after 1000 conflicts), never.
    CompileOptions at_once, later, without;
    for (CompileOptions* o : {&at_once, &later, &without})
      o->parameters.emplace("explain-seconds", "0");
    at_once.parameters.emplace("rectangles", "at-once");
    without.parameters.emplace("rectangles", "off");
    const CompileResult fast = run_compiler(sat(), s, at_once);
    const CompileResult deferred = run_compiler(sat(), s, later);
    const CompileResult slow = run_compiler(sat(), s, without);
    CHECK(fast.status == CompileStatus::unbuildable);
    CHECK(deferred.status == CompileStatus::unbuildable);
    CHECK(slow.status == CompileStatus::unbuildable);
    CHECK(fast.statistics.nodes <= 10);
    CHECK(slow.statistics.nodes > 10 * fast.statistics.nodes + 40);
    CHECK(deferred.statistics.nodes <= std::min<std::uint64_t>(slow.statistics.nodes, 1010));
  }
}

TEST_CASE("the start-rectangle clauses change no verdict", "[sat]") {
  // Terrain of 6 x 6 to 12 x 12 as generated (start in a corner) and with the start moved to a
  // random location, so that the rectangles lie in all four quadrants of the start. The clauses
  // are implied constraints: with and without them the verdicts agree (and run_compiler
  // validates every map).
  Random random(41);
  int decided = 0, unbuildable = 0, moved = 0;
  for (const std::uint32_t n : {6u, 8u, 10u, 12u})
    for (const double holes : {0.05, 0.125, 0.25})
      for (std::uint64_t seed = 1; seed <= 25; ++seed) {
        GeneratorOptions g;
        g.size = n, g.seed = seed, g.holes = holes;
        Structure s = generate_terrain(g).structure;
        for (const bool move_start : {false, true}) {
          if (move_start) {
            const Index v = static_cast<Index>(random.below(s.cell_count()));
            if (!s.is_location(v) || s.is_exit(v)) continue;
            s.set_start(v);
            ++moved;
          }
          CompileOptions with, without;
          for (CompileOptions* o : {&with, &without}) o->parameters.emplace("explain-seconds", "0");
          with.parameters.emplace("rectangles", "at-once");  // small: never 1000 conflicts
          without.parameters.emplace("rectangles", "off");
          const CompileResult a = run_compiler(sat(), s, with);
          const CompileResult b = run_compiler(sat(), s, without);
          INFO(format_structure(s));
          REQUIRE(a.status != CompileStatus::undecided);
          CHECK(a.status == b.status);
          ++decided;
          unbuildable += a.status == CompileStatus::unbuildable;
        }
      }
  CHECK(decided > 450);
  CHECK(moved > 150);
  CHECK(unbuildable > 25);
  CHECK(decided - unbuildable > 50);
}

TEST_CASE("sat stops at its limits with undecided", "[sat]") {
  // Without the start-rectangle clauses the bay takes the solver thousands of conflicts.
  const Structure s = bay_beside_the_border(40);
  CompileOptions options;
  options.parameters.emplace("explain-seconds", "0");
  options.parameters.emplace("rectangles", "off");
  options.node_limit = 50;
  const CompileResult limited = run_compiler(sat(), s, options);
  CHECK(limited.status == CompileStatus::undecided);
  CHECK_THAT(limited.reason, Catch::Contains("node limit"));
  std::atomic<bool> cancel{true};
  CompileOptions cancelled;
  cancelled.cancel = &cancel;
  cancelled.parameters.emplace("explain-seconds", "0");
  cancelled.parameters.emplace("rectangles", "off");
  CHECK(run_compiler(sat(), s, cancelled).status == CompileStatus::undecided);
  CompileOptions memory;
  memory.memory_limit_kb = 1024;  // less than the process holds already
  memory.parameters.emplace("explain-seconds", "0");
  memory.parameters.emplace("rectangles", "off");
  const CompileResult by_memory = run_compiler(sat(), s, memory);
  CHECK(by_memory.status == CompileStatus::undecided);
  CHECK_THAT(by_memory.reason, Catch::Contains("memory limit of 1 MB reached"));
  CompileOptions unlimited;
  unlimited.parameters.emplace("explain-seconds", "0");
  unlimited.parameters.emplace("rectangles", "off");
  const CompileResult decided = run_compiler(sat(), s, unlimited);
  CHECK(decided.status == CompileStatus::unbuildable);
  CHECK(decided.statistics.nodes > 50);
}

TEST_CASE(
    "unbuildable without a certificate: the conflicting locations are unsatisfiable "
    "together, and each one is needed",
    "[sat][explain]") {
  Random random(12);
  int explained = 0, minimal = 0;
  for (int round = 0; round < 200000 && explained < 25; ++round) {
    // Mostly heights 1 and 2, so that fewer structures fail a certificate at once.
    Structure s = termes::testing::random_structure_with_several_exits(random, 4, 4, 5);
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.height(i) == 3 && random.below(3) != 0) s.set_height(i, 1);
    std::size_t edge_count = 0;
    for_each_adjacent_pair(s, [&](Index, Index) { ++edge_count; });
    if (edge_count > 16 || find_unbuildability_certificate(s) || brute_force_map(s)) continue;
    CompileOptions options;
    options.parameters.emplace("explain-seconds", "5");
    const CompileResult r = run_compiler(sat(), s, options);
    REQUIRE(r.status == CompileStatus::unbuildable);
    const auto conflict = find_conflicting_locations(s, options);
    REQUIRE(conflict);
    INFO(format_structure(s) << describe(s, *conflict));
    CHECK(r.highlighted == conflict->locations);
    CHECK_THAT(r.reason, Catch::Contains("cannot be ordered together"));
    CHECK(local_conditions_satisfiable(s, conflict->locations) == false);
    CHECK_FALSE(subset_satisfiable_by_enumeration(s, conflict->locations));
    if (conflict->proved_minimal) {
      ++minimal;
      for (std::size_t k = 0; k < conflict->locations.size(); ++k) {
        std::vector<Index> rest = conflict->locations;
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
        CHECK(subset_satisfiable_by_enumeration(s, rest));
      }
    }
    ++explained;
  }
  CHECK(explained >= 20);
  CHECK(minimal == explained);  // small structures: the shrinking always finishes
}

TEST_CASE("a buildable structure has no conflicting locations", "[sat][explain]") {
  const Structure s = parse_structure("1 1S 2 2E\n1 1 3 3\n1 1 1 3\n2 1 1 2\n", "test");
  CHECK_FALSE(find_conflicting_locations(s, {}));
  std::vector<Index> all;
  for (Index v = 0; v < s.cell_count(); ++v) all.push_back(v);
  CHECK(local_conditions_satisfiable(s, all) == true);
}
