// `exact`: complete and sound. Its verdicts are compared with the exhaustive oracle and with both
// CSP compilers; its complete search is tested on its own (where breadth-first disassembly and the
// certificates would otherwise decide first); every map goes through the shared validator.
#include <catch2/catch.hpp>

#include <limits>

#include <fmt/format.h>

#include "bfd/disassembly.hpp"
#include "bfd/greedy.hpp"
#include "bfd/registry.hpp"
#include "bfd/removal_search.hpp"
#include "support/brute_force.hpp"
#include "support/random_structure.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/construction/construction_quality.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;
using termes::testing::brute_force_map;
using termes::testing::random_structure;

namespace {

const Compiler& compiler(const std::string& name) { return *builtin_compilers().find(name); }

bool has_extra(const CompileResult& r, const std::string& key) {
  for (const auto& [k, v] : r.statistics.extra)
    if (k == key) return true;
  return false;
}

// The search alone, as exact would run it after Alg. 1 and the certificates.
bfd::RemovalSearchOutcome search(const Structure& s, const bfd::RemovalSearchOptions& o = {}) {
  const CompileOptions options;
  StopCondition stop(options);
  return bfd::search_removal_order(s, stop, o);
}

// Whether the search may run at all: it needs connected exits-first disassembly (certificates).
bool search_applies(const Structure& s) {
  return !check_exits(s) && !check_biconnected(s) && !check_connected(s);
}

// The verdicts of exact (with the given objective), sat and both CSP compilers against the
// brute-force oracle, and the removal-order search's where it applies. The objective changes
// which map exact returns, never its verdict.
enum class ExactObjective { construction, any };
std::string check_against_oracle(const Structure& s,
                                 ExactObjective objective = ExactObjective::construction) {
  const bool buildable = brute_force_map(s).has_value();
  const CompileStatus expected = buildable ? CompileStatus::map : CompileStatus::unbuildable;
  CompileOptions exact_options;
  if (objective == ExactObjective::any) exact_options.parameters["objective"] = "any";
  for (const char* name : {"exact", "sat", "edge-csp", "location-csp"}) {
    const CompileResult r = run_compiler(
        compiler(name), s, std::string_view(name) == "exact" ? exact_options : CompileOptions{});
    if (r.status != expected)
      return fmt::format("{} says {}, the oracle {}, for\n{}", name, to_string(r.status),
                         to_string(expected), format_structure(s));
  }
  if (search_applies(s)) {
    const auto outcome = search(s);
    const bool found = outcome.end == bfd::RemovalSearchEnd::found;
    if (found != buildable || outcome.end == bfd::RemovalSearchEnd::stopped)
      return fmt::format("the search alone says {}, the oracle {}, for\n{}", found ? "map" : "none",
                         to_string(expected), format_structure(s));
    if (found && !validate_map(s, bfd::map_from_removal_order(s, outcome.order)).valid())
      return "the search's order gives an invalid map for\n" + format_structure(s);
  }
  return {};
}

}  // namespace

TEST_CASE("exact is registered first, complete, and the default", "[exact]") {
  const auto compilers = builtin_compilers().compilers();
  REQUIRE_FALSE(compilers.empty());
  CHECK(compilers.front()->name() == "exact");
  CHECK(std::string(default_compiler_name) == "exact");
  CHECK(compilers.front()->is_complete());
}

TEST_CASE("exact compiles the buildable structures on which Alg. 1 gets stuck", "[exact]") {
  // The README example, fact 1 of docs/compilers.md and the smallest found by the completeness study (9 locations).
  for (const char* text :
       {"1 1S 2 2E\n1 1 3 3\n1 1 1 3\n2 1 1 2\n", "1S 1 1 1 1\n2 1 1 1 1\n3 3 1 2 1\n3 3 3 3 1E\n",
        "1E 2S 1\n2 3 1\n1 1 1\n"}) {
    const Structure s = parse_structure(text, "test");
    REQUIRE(run_compiler(compiler("bfd-planar"), s).status == CompileStatus::undecided);
    const CompileResult r = run_compiler(compiler("exact"), s);
    REQUIRE(r.status == CompileStatus::map);
    CHECK(validate_map(s, *r.map).valid());
    // The patient greedy phase (retries at every neighbour's removal) finds these: with
    // objective=any its map is the one returned.
    CompileOptions any;
    any.parameters["objective"] = "any";
    const CompileResult first = run_compiler(compiler("exact"), s, any);
    REQUIRE(first.status == CompileStatus::map);
    CHECK(has_extra(first, "decided_by_greedy"));
    CHECK(has_extra(r, "estimated_steps_greedy"));
  }
}

TEST_CASE("the farthest-first greedy removes every exit before anything else", "[exact]") {
  // Found by `completeness-study --class exits5`: the exit at (1,0) is the nearest location to
  // the start's side of the structure; ordered by distance alone it waited, its neighbours were
  // removed first, and the greedy got stuck (42% of that class's buildable structures).
  const Structure s = parse_structure(
      ".  .  .  .  3E\n"
      "3E .  2  3  3\n"
      "3  .  3  .  3S\n"
      "2  1  2  .  3\n"
      ".  2  3  3  3E\n",
      "test");
  REQUIRE(brute_force_map(s).has_value());
  const CompileResult r = bfd::greedy_disassembly(s, {}, bfd::GreedyPolicy::farthest_from_start);
  REQUIRE(r.status == CompileStatus::map);
  CHECK(validate_map(s, *r.map).valid());
}

TEST_CASE("exact --set objective=any takes bfd-planar's map when Alg. 1 succeeds", "[exact]") {
  const GeneratedStructure g = generate(Family::random_buildable, {30, 2, 7});
  const CompileResult planar = run_compiler(compiler("bfd-planar"), g.structure);
  CompileOptions any;
  any.parameters["objective"] = "any";
  const CompileResult exact = run_compiler(compiler("exact"), g.structure, any);
  REQUIRE(planar.status == CompileStatus::map);
  REQUIRE(exact.status == CompileStatus::map);
  CHECK(*exact.map == *planar.map);
  CHECK(has_extra(exact, "decided_by_bfd_planar"));
  CHECK_FALSE(has_extra(exact, "estimated_steps_bfd_planar"));
  any.parameters["objective"] = "fastest";
  CHECK_THROWS_WITH(run_compiler(compiler("exact"), g.structure, any),
                    Catch::Contains("expected construction, any"));
}

namespace {
double extra_value(const CompileResult& r, const std::string& name) {
  for (const auto& [key, value] : r.statistics.extra)
    if (key == name) return value;
  return -1;
}
}  // namespace

TEST_CASE("exact's default objective returns the candidate map estimated to build fastest",
          "[exact][quality]") {
  // Terrain 16 x 16, holes 0.05, seed 4 (heights up to 4): the first map found (Alg. 1's) takes
  // about 5 times as many simulated steps as the CSP compilers' (docs/results.md).
  GeneratorOptions o{16, 4, 4};
  o.holes = 0.05;
  const Structure s = generate(Family::terrain, o).structure;
  CompileOptions any;
  any.parameters["objective"] = "any";
  const CompileResult first = run_compiler(compiler("exact"), s, any);
  const CompileResult chosen = run_compiler(compiler("exact"), s);
  REQUIRE(first.status == CompileStatus::map);
  REQUIRE(chosen.status == CompileStatus::map);
  CHECK(validate_map(s, *chosen.map).valid());
  // Every candidate was estimated, and the chosen one has the smallest estimate.
  double smallest = std::numeric_limits<double>::infinity();
  std::string smallest_name;
  for (const char* name : {"bfd_planar", "greedy", "location_csp", "edge_csp", "sat"}) {
    const double e = extra_value(chosen, std::string("estimated_steps_") + name);
    if (e >= 0 && e < smallest) smallest = e, smallest_name = name;
  }
  REQUIRE(smallest_name != "");
  CHECK(has_extra(chosen, "chosen_" + smallest_name));
  const auto estimate = [&](const Map& map) {
    return assess_construction(s, map).optimised->estimated_steps;
  };
  // (exact's estimates use 100 optimisation steps, assess_construction's default 300.)
  CHECK(estimate(*chosen.map) == Approx(smallest).epsilon(0.01));
  CHECK(estimate(*chosen.map) < estimate(*first.map));
}

TEST_CASE(
    "where both greedy phases get stuck, exact's default objective compares the CSP "
    "compilers' maps with the solver's",
    "[exact]") {
  // A buildable 4 x 4 structure on which neither Alg. 1 nor the farthest-first greedy finds a
  // map (the first of random_structure(Random(7), 4, 4, ...) with that property): the solver's
  // map then comes from exact's last phase.
  const Structure stuck = parse_structure(
      "2E 1  2  2\n"
      "3  3  2  3\n"
      "3  1S 3  2\n"
      "2  2  1  1\n",
      "test");
  REQUIRE(brute_force_map(stuck));
  REQUIRE_FALSE(bfd::greedy_disassembly(stuck, {}, bfd::GreedyPolicy::breadth_first).map);
  REQUIRE_FALSE(bfd::greedy_disassembly(stuck, {}, bfd::GreedyPolicy::farthest_from_start).map);
  const CompileResult chosen = run_compiler(compiler("exact"), stuck);
  REQUIRE(chosen.status == CompileStatus::map);
  CHECK(validate_map(stuck, *chosen.map).valid());
  CHECK(extra_value(chosen, "estimated_steps_sat") > 0);
  CHECK(extra_value(chosen, "estimated_steps_greedy") < 0);
  CompileOptions any;
  any.parameters["objective"] = "any";
  const CompileResult first = run_compiler(compiler("exact"), stuck, any);
  REQUIRE(first.status == CompileStatus::map);
  CHECK(extra_value(first, "estimated_steps_sat") < 0);
}

// The exhaustive class of the CSP compilers' tests (tests/termes/test_csp_compilers.cpp): every
// 3x3 grid with heights 1..3, the start at (0,0) and a single exit anywhere else, plus the start
// on a side or in the centre with the corner exits that can be buildable (216,513 structures).
TEST_CASE(
    "exact agrees with the oracle and both CSP compilers on every 3x3 with heights 1..3 "
    "of the CSP compilers' exhaustive class",
    "[exact][exhaustive]") {
  const std::vector<std::pair<Cell, std::vector<Cell>>> classes{
      {{0, 0}, {{0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}}},
      {{0, 1}, {{0, 0}, {2, 0}}},
      {{1, 1}, {{0, 0}}}};
  std::uint64_t searched = 0, structures = 0;
  for (const auto& [start, exits] : classes)
    for (const Cell exit : exits)
      for (int code = 0; code < 19683; ++code) {
        Structure s(3, 3);
        int rest = code;
        for (Index i = 0; i < 9; ++i, rest /= 3) s.set_height(i, static_cast<Height>(1 + rest % 3));
        s.set_start(s.index(start));
        s.add_exit(s.index(exit));
        // Every 3x3 structure: the verdict is what is checked, so exact returns its first map
        // (its default objective is exercised by the random cross-checks below).
        const std::string problem = check_against_oracle(s, ExactObjective::any);
        if (!problem.empty()) FAIL(problem);
        searched += search_applies(s);
        ++structures;
      }
  CHECK(structures == 19683u * 11u);
  CHECK(searched > 1000);  // the search itself was exercised, not only Alg. 1 and certificates
}

TEST_CASE(
    "exact agrees with the oracle and both CSP compilers on random small structures with "
    "holes and several exits",
    "[exact]") {
  Random random(99);
  for (int round = 0; round < 2500; ++round) {
    const auto rows = static_cast<std::uint32_t>(random.between(2, 4));
    const auto cols = static_cast<std::uint32_t>(random.between(3, 5));
    const Structure s = random_structure(random, rows, cols, round % 2 == 0 ? 0 : 6);
    const std::string problem = check_against_oracle(s);
    if (!problem.empty()) FAIL(problem);
  }
}

TEST_CASE(
    "exact agrees with the oracle and both CSP compilers on structures with two or three "
    "exits, and the greedy phase's maps are valid",
    "[exact][exits]") {
  Random random(2026);
  int buildable = 0, greedy_maps = 0;
  for (int round = 0; round < 4000; ++round) {
    const auto cols = static_cast<std::uint32_t>(random.between(3, 5));
    const Structure s = termes::testing::random_structure_with_several_exits(random, 4, cols, 5);
    const std::string problem = check_against_oracle(s);
    if (!problem.empty()) FAIL(problem);
    if (!brute_force_map(s)) continue;
    ++buildable;
    const CompileResult greedy =
        bfd::greedy_disassembly(s, {}, bfd::GreedyPolicy::farthest_from_start);
    if (!greedy.map) continue;
    ++greedy_maps;
    INFO(format_structure(s));
    CHECK(validate_map(s, *greedy.map).valid());
  }
  CHECK(buildable > 100);
  // The farthest-first greedy takes the exits first and so rarely gets stuck here (measured on
  // 5 x 5: 1.3% of the buildable structures); breadth-first order fails on about 15%.
  CHECK(greedy_maps * 10 >= buildable * 9);
}

TEST_CASE("the search's pruning changes no verdict: safe leaf moves and the memo", "[exact]") {
  Random random(5);
  int compared = 0;
  for (int round = 0; round < 6000; ++round) {
    Structure s = random_structure(random, 4, 4, 8);
    // Heights 1..2 mostly: more structures pass the certificates, so the search has work.
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.height(i) == 3 && random.below(4) != 0) s.set_height(i, 2);
    if (!search_applies(s)) continue;
    bfd::RemovalSearchOptions plain;
    plain.safe_leaf_moves = false;
    plain.memo_bytes = 0;
    const bool with = search(s).end == bfd::RemovalSearchEnd::found;
    const bool without = search(s, plain).end == bfd::RemovalSearchEnd::found;
    INFO(format_structure(s));
    CHECK(with == without);
    CHECK(with == brute_force_map(s).has_value());
    ++compared;
  }
  CHECK(compared > 300);
}

TEST_CASE("the smallest rafts: unbuildable by exhaustive search alone, and by exact",
          "[exact][exhaustive]") {
  for (const std::uint32_t n : {5u, 6u, 7u}) {
    INFO("rafts " << n);
    const GeneratedStructure g = generate(Family::rafts, {n, 1, 7});
    CHECK(search(g.structure).end == bfd::RemovalSearchEnd::exhausted);
    const CompileResult r = run_compiler(compiler("exact"), g.structure);
    CHECK(r.status == CompileStatus::unbuildable);
    CHECK_THAT(r.reason, Catch::Contains("Property 2"));
  }
}

TEST_CASE("exact proves the unbuildable families and explains why", "[exact]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const GeneratedStructure g = generate(Family::random_unbuildable, {40, seed, 7});
    const CompileResult r = run_compiler(compiler("exact"), g.structure);
    CHECK(r.status == CompileStatus::unbuildable);
    CHECK(r.reason == g.unbuildable_reason);
    CHECK_FALSE(r.highlighted.empty());
  }
  const GeneratedStructure rafts = generate(Family::rafts, {60, 1, 7});
  CHECK(run_compiler(compiler("exact"), rafts.structure).status == CompileStatus::unbuildable);
}

TEST_CASE("exact stops at limits with undecided and says where", "[exact]") {
  // A bay beside the bottom border (a raised 3 x 3 block reached over a two-cell ramp): no
  // certificate applies, and without the start-rectangle clauses (which refute it at once) the
  // solver needs thousands of conflicts to prove it unbuildable.
  std::string text;
  for (std::uint32_t r = 0; r < 30; ++r) {
    for (std::uint32_t c = 0; c < 30; ++c) {
      const int h = r >= 26 && r <= 28 && c >= 12 && c <= 14 ? 4
                    : r == 25 && (c == 12 || c == 13)        ? 3
                                                             : 2;
      text += fmt::format("{}{} ", h, r == 0 && c == 0 ? "S" : r == 29 && c == 29 ? "E" : "");
    }
    text += '\n';
  }
  const Structure s = parse_structure(text, "bay");
  REQUIRE_FALSE(find_unbuildability_certificate(s));
  CompileOptions options;
  options.node_limit = 20;
  options.parameters.emplace("explain-seconds", "0");
  options.parameters.emplace("rectangles", "off");
  const CompileResult r = run_compiler(compiler("exact"), s, options);
  CHECK(r.status == CompileStatus::undecided);
  CHECK_THAT(r.reason, Catch::Contains("node limit"));
  std::atomic<bool> cancel{true};
  CompileOptions cancelled;
  cancelled.cancel = &cancel;
  cancelled.parameters.emplace("explain-seconds", "0");
  CHECK(run_compiler(compiler("exact"), s, cancelled).status == CompileStatus::undecided);
  CompileOptions unlimited;
  unlimited.parameters.emplace("explain-seconds", "0");
  CHECK(run_compiler(compiler("exact"), s, unlimited).status == CompileStatus::unbuildable);
}
