// Edge-CSP (Sec. 4) and Location-CSP (Sec. 5): every map they return goes through the shared
// validator (run_compiler), and their verdicts are compared with the independent exhaustive
// oracle (tests/support/brute_force.hpp) on
//  * every 3x3 grid with heights 1..3, the start at (0,0) and a single exit anywhere else
//    (19,683 x 8 = 157,464 structures), split into three test cases by the exit's row; and, as
//    only corner exits can be buildable there, also with the start on a side ((0,1), exits
//    (0,0) and (2,0)) or in the centre (exit (0,0)): 59,049 more, covering every start/corner-exit
//    pair up to symmetry;
//  * random samples: 3x3 grids with heights 1..3 and other start/exit pairs (also two exits),
//    and 3x4 / 4x4 grids with holes, also with every generic ordering;
//  * beyond the oracle's reach, perturbed random buildable 7x7 grids, where the two must agree;
// and run on the generated families, the bundled example (docs/examples/developers.txt), and
// under limits.
#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "support/brute_force.hpp"
#include "support/random_structure.hpp"
#include "support/structure_text.hpp"
#include "termes/compilers/csp_models/edge_csp.hpp"
#include "termes/compilers/csp_models/location_csp.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"

using namespace termes;
using termes::testing::brute_force_map;
using termes::testing::parse;
using termes::testing::random_structure;

namespace {

const std::vector<std::string> csp_compilers{"edge-csp", "location-csp"};

const Compiler& compiler_named(const std::string& name) {
  const Compiler* compiler = builtin_compilers().find(name);
  if (compiler == nullptr) throw std::logic_error("no compiler named " + name);
  return *compiler;
}

// Compiles `s` with both CSP compilers and compares with the oracle. Returns a description of
// the first disagreement, or an empty string. A limit may make a compiler undecided; with
// `limited` that is accepted, any other verdict must still be right.
std::string disagreement(const Structure& s, const CompileOptions& options = {},
                         bool limited = false) {
  const bool buildable = brute_force_map(s).has_value();
  for (const std::string& name : csp_compilers) {
    const CompileResult result = run_compiler(compiler_named(name), s, options);
    const CompileStatus expected = buildable ? CompileStatus::map : CompileStatus::unbuildable;
    if (result.status == expected) continue;
    if (limited && result.status == CompileStatus::undecided) continue;
    const auto given = [&](std::string_view option) {
      const auto it = options.parameters.find(option);
      return it == options.parameters.end() ? std::string{} : it->second;
    };
    return fmt::format("{} says {} but the oracle says {} (orderings '{}' / '{}') for\n{}", name,
                       to_string(result.status), to_string(expected), given("variable-ordering"),
                       given("value-ordering"), format_structure(s));
  }
  return {};
}

// Sets the heights of a grid from the base-3 digits of `code` (heights 1..3).
void set_heights_from_code(Structure& s, std::uint32_t code) {
  for (Index i = 0; i < s.cell_count(); ++i, code /= 3) s.set_height(i, 1 + code % 3);
}

struct SweepOutcome {
  std::string first_disagreement;
  std::uint64_t buildable = 0;
  std::uint64_t unbuildable = 0;
};

// Every 3x3 grid with heights 1..3, the start at `start` and the single exit at `exit`.
SweepOutcome sweep_3x3(Cell start, Cell exit) {
  SweepOutcome outcome;
  for (std::uint32_t code = 0; code < 19683; ++code) {
    Structure s(3, 3);
    set_heights_from_code(s, code);
    s.set_start(s.index(start));
    s.add_exit(s.index(exit));
    if (brute_force_map(s))
      ++outcome.buildable;
    else
      ++outcome.unbuildable;
    if (outcome.first_disagreement.empty()) outcome.first_disagreement = disagreement(s);
  }
  return outcome;
}

// An exit with neighbours on opposite sides (every non-corner cell of a full 3x3 grid) is never
// buildable (Property 2); the corners are where the search has work to do.
void check_sweep(Cell start, std::initializer_list<Cell> exits) {
  for (const Cell exit : exits) {
    const SweepOutcome outcome = sweep_3x3(start, exit);
    INFO("start " << format_cell(start) << ", exit " << format_cell(exit) << ": "
                  << outcome.buildable << " buildable, " << outcome.unbuildable << " unbuildable");
    CHECK(outcome.first_disagreement == "");
    const bool corner = exit.row != 1 && exit.col != 1;
    CHECK((outcome.buildable > 0) == corner);
    CHECK(outcome.unbuildable > 0);
  }
}

CompileOptions with_orderings(std::string_view variable, std::string_view value) {
  CompileOptions options;
  if (!variable.empty()) options.parameters["variable-ordering"] = variable;
  if (!value.empty()) options.parameters["value-ordering"] = value;
  return options;
}

}  // namespace

TEST_CASE("both CSP compilers are registered, complete, by the names of docs/compilers.md",
          "[csp-compilers]") {
  for (const std::string& name : csp_compilers) {
    const Compiler& c = compiler_named(name);
    CHECK(c.name() == name);
    CHECK(c.is_complete());
  }
  CHECK_THAT(compiler_named("edge-csp").description(), Catch::Contains("Sec. 4"));
  CHECK_THAT(compiler_named("location-csp").description(), Catch::Contains("Sec. 5"));
}

TEST_CASE("Edge-CSP model: one variable per edge, start and exit edges fixed", "[csp-compilers]") {
  const Structure s = parse("1S 1 1\n1 1 1E\n");
  const EdgeCspModel model(s);
  CHECK(model.edge_count() == 7);
  CHECK(model.unbuildable_reason().empty());
  const csp::Model& m = model.csp_model();
  // (0,0)-(0,1): only away from the start; (1,1)-(1,2): only into the exit.
  const csp::Variable start_east = *model.edge_variable(s.index(0, 0), Direction::east);
  CHECK(m.initial_values(start_east) == std::vector<csp::Value>{EdgeCspModel::forward});
  const csp::Variable exit_west = *model.edge_variable(s.index(1, 2), Direction::west);
  CHECK(m.initial_values(exit_west) == std::vector<csp::Value>{EdgeCspModel::forward});
  CHECK(m.initial_values(*model.edge_variable(s.index(0, 1), Direction::south)).size() == 2);
  CHECK_FALSE(model.edge_variable(s.index(0, 0), Direction::north));
  // Property 2: a W/E pair at (0,1) and (1,1), no N/S pair in two rows.
  CHECK(m.binary_constraints().size() == 2);
}

TEST_CASE("Location-CSP model: the domains hold the locally valid in/out combinations",
          "[csp-compilers]") {
  const Structure s = parse("1S 1 1\n1 1 1\n1 1 1E\n");
  const LocationCspModel model(s);
  const csp::Model& m = model.csp_model();
  const auto domain = [&](std::uint32_t r, std::uint32_t c) {
    return m.initial_values(model.location_variable(s.index(r, c)));
  };
  const auto bits = [](std::initializer_list<Direction> ds) {
    csp::Value v = 0;
    for (const Direction d : ds) v |= direction_bit(d);
    return v;
  };
  CHECK(domain(0, 0) == std::vector<csp::Value>{bits({Direction::east, Direction::south})});
  CHECK(domain(2, 2) == std::vector<csp::Value>{0});
  // The centre: inputs from one side or from two adjacent sides (never opposite ones), and at
  // least one output: 4 + 4 combinations.
  CHECK(domain(1, 1).size() == 8);
  CHECK(m.binary_constraints().size() == 12);
}

TEST_CASE("small cases: maps, and unbuildable with a reason", "[csp-compilers]") {
  for (const std::string& name : csp_compilers) {
    INFO(name);
    const Compiler& c = compiler_named(name);
    CHECK(run_compiler(c, parse("1S 1E\n")).status == CompileStatus::map);
    CHECK(run_compiler(c, parse("1S\n2\n3E\n")).status == CompileStatus::map);
    // Fact 1 of docs/compilers.md: buildable although BFD with a FIFO frontier gets stuck.
    CHECK(run_compiler(c, parse("1S 1 1 1 1\n2 1 1 1 1\n3 3 1 2 1\n3 3 3 3 1E\n")).status ==
          CompileStatus::map);

    const CompileResult between = run_compiler(c, parse("1S 1 1\n1 1E 1\n1 1 1\n"));
    CHECK(between.status == CompileStatus::unbuildable);
    CHECK_FALSE(between.reason.empty());
    const CompileResult steep = run_compiler(c, parse("1S 3 1E\n"));
    CHECK(steep.status == CompileStatus::unbuildable);
    const CompileResult neighbours = run_compiler(c, parse("1S 1 1E\n1 1 1E\n"));
    CHECK(neighbours.status == CompileStatus::unbuildable);
  }
  CHECK_THAT(run_compiler(compiler_named("edge-csp"), parse("1S 1 1E\n1 1 1E\n")).reason,
             Catch::Contains("the exits (0,2) and (1,2) are neighbours"));
  CHECK_THAT(run_compiler(compiler_named("location-csp"), parse("1S 1 1\n1 1E 1\n1 1 1\n")).reason,
             Catch::Contains("the exit (1,1) has neighbours on opposite sides"));
  CHECK_THAT(run_compiler(compiler_named("edge-csp"), parse("1S 1 1\n1 3 1\n1 1 1E\n")).reason,
             Catch::Contains("(1,1) has no traversable neighbour"));
  // A walled-off 2 x 2 pocket entered through (3,1), a cut vertex: found by search.
  const Structure pocket = parse("1S 1 1 1E\n1 1 . .\n1 . 1 1\n1 1 1 1\n");
  const CompileResult edge = run_compiler(compiler_named("edge-csp"), pocket);
  CHECK(edge.status == CompileStatus::unbuildable);
  CHECK_THAT(edge.reason, Catch::StartsWith("exhaustive search (Edge-CSP (Sec. 4)): no "
                                            "assignment of directions to the 14 edges"));
  CHECK_THAT(edge.reason, Catch::Contains(" nodes, "));
  const CompileResult location = run_compiler(compiler_named("location-csp"), pocket);
  CHECK(location.status == CompileStatus::unbuildable);
  CHECK_THAT(location.reason, Catch::Contains("to the 13 locations satisfies Properties 1-5"));
}

TEST_CASE("the bundled example is compiled by both", "[csp-compilers]") {
  const Structure s = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/developers.txt");
  for (const std::string& name : csp_compilers) {
    INFO(name);
    const CompileResult result = run_compiler(compiler_named(name), s);
    REQUIRE(result.status == CompileStatus::map);
    CHECK(result.map.has_value());
  }
}

TEST_CASE("exhaustive 3x3, heights 1..3, start (0,0): exits in the first row",
          "[csp-compilers][exhaustive]") {
  check_sweep({0, 0}, {{0, 1}, {0, 2}});
}

TEST_CASE("exhaustive 3x3, heights 1..3, start (0,0): exits in the middle row",
          "[csp-compilers][exhaustive]") {
  check_sweep({0, 0}, {{1, 0}, {1, 1}, {1, 2}});
}

TEST_CASE("exhaustive 3x3, heights 1..3, start (0,0): exits in the last row",
          "[csp-compilers][exhaustive]") {
  check_sweep({0, 0}, {{2, 0}, {2, 1}, {2, 2}});
}

TEST_CASE("exhaustive 3x3, heights 1..3: start on a side or in the centre, exit in a corner",
          "[csp-compilers][exhaustive]") {
  check_sweep({0, 1}, {{0, 0}, {2, 0}});
  check_sweep({1, 1}, {{0, 0}});
}

TEST_CASE("random 3x3 structures with other start/exit pairs agree with the oracle",
          "[csp-compilers]") {
  Random random(4);
  for (int k = 0; k < 3000; ++k) {
    const Structure s = random_structure(random, 3, 3, 0);
    const std::string problem = disagreement(s);
    REQUIRE(problem == "");
  }
}

TEST_CASE("random 3x4 and 4x4 structures with holes agree with the oracle", "[csp-compilers]") {
  Random random(5);
  for (int k = 0; k < 1500; ++k) {
    const Structure s = random_structure(random, 3 + static_cast<std::uint32_t>(k % 2), 4, 6);
    const std::string problem = disagreement(s);
    REQUIRE(problem == "");
  }
}

TEST_CASE(
    "the face constraints instead of the cycle check keep both compilers complete and "
    "sound, also with the start inside and several exits",
    "[csp-compilers][faces]") {
  Random random(15);
  CompileOptions faces;
  faces.parameters = {{"acyclicity", "faces"}};
  for (int k = 0; k < 2500; ++k) {
    const Structure s =
        k % 2 == 0 ? random_structure(random, 3 + static_cast<std::uint32_t>(k % 3 == 0), 4, 6)
                   : termes::testing::random_structure_with_several_exits(random, 4, 4, 6);
    const std::string problem = disagreement(s, faces);
    REQUIRE(problem == "");
  }
  // The whole 3 x 3 class with the start in a corner and the exit opposite.
  const SweepOutcome corner = [] {
    SweepOutcome outcome;
    CompileOptions options;
    options.parameters = {{"acyclicity", "faces"}};
    for (std::uint32_t code = 0; code < 19683; ++code) {
      Structure s(3, 3);
      set_heights_from_code(s, code);
      s.set_start(s.index(0, 0));
      s.add_exit(s.index(2, 2));
      if (outcome.first_disagreement.empty()) outcome.first_disagreement = disagreement(s, options);
    }
    return outcome;
  }();
  CHECK(corner.first_disagreement == "");
  CompileOptions unknown;
  unknown.parameters = {{"acyclicity", "none"}};
  CHECK_THROWS_WITH(run_compiler(compiler_named("edge-csp"), parse("1S 1E\n"), unknown),
                    Catch::Contains("expected cycle-check, faces"));
}

TEST_CASE("every variable and value ordering keeps both compilers complete and sound",
          "[csp-compilers]") {
  Random random(6);
  std::vector<Structure> sample;
  for (int k = 0; k < 400; ++k) sample.push_back(random_structure(random, 3, 3 + k % 2, 8));
  for (const std::string_view variable : csp_variable_ordering_names)
    for (const std::string_view value : csp_value_ordering_names) {
      const CompileOptions options = with_orderings(variable, value);
      for (const Structure& s : sample) {
        const std::string problem = disagreement(s, options);
        REQUIRE(problem == "");
      }
    }
}

TEST_CASE("beyond the oracle: Edge-CSP and Location-CSP agree on perturbed 7x7 structures",
          "[csp-compilers]") {
  // Random buildable 7 x 7 terrains (heights 1..3) with one or two cells changed to a random
  // height or a hole: a mix of buildable and unbuildable structures too large for the oracle.
  Random random(8);
  CompileOptions limited;
  limited.node_limit = 100000;
  std::uint64_t decided = 0, buildable = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Structure s = generate(Family::random_buildable, {7, seed, 3}).structure;
    for (std::uint64_t changes = 1 + random.below(2); changes > 0; --changes) {
      const Index cell = static_cast<Index>(random.below(s.cell_count()));
      if (s.is_start(cell) || s.is_exit(cell)) continue;
      s.set_height(cell, static_cast<Height>(random.below(5)));  // 0: a hole
    }
    const CompileResult edge = run_compiler(compiler_named("edge-csp"), s, limited);
    const CompileResult location = run_compiler(compiler_named("location-csp"), s, limited);
    if (edge.status == CompileStatus::undecided || location.status == CompileStatus::undecided)
      continue;
    ++decided;
    if (edge.status == CompileStatus::map) ++buildable;
    INFO(format_structure(s));
    REQUIRE(edge.status == location.status);
  }
  INFO(decided << " decided by both, " << buildable << " buildable");
  CHECK(decided > 200);
  CHECK(buildable > 20);
  CHECK(decided - buildable > 20);
}

TEST_CASE("unknown ordering names are refused with the list of names", "[csp-compilers]") {
  const Structure s = parse("1S 1E\n");
  for (const std::string& name : csp_compilers) {
    CHECK_THROWS_WITH(run_compiler(compiler_named(name), s, with_orderings("fastest", "")),
                      Catch::Contains("closest-to-start, input, smallest-domain"));
    CHECK_THROWS_WITH(run_compiler(compiler_named(name), s, with_orderings("", "best")),
                      Catch::Contains("away-from-start"));
    // Also when the structure is refused before any search.
    CHECK_THROWS_AS(
        run_compiler(compiler_named(name), parse("1S 3 1E\n"), with_orderings("fastest", "")),
        std::invalid_argument);
  }
}

TEST_CASE("flat squares: the paper's orderings never backtrack", "[csp-compilers]") {
  for (const std::uint32_t n : {2u, 3u, 7u, 20u, 40u}) {
    const Structure s = generate(Family::flat, {n, 1, 7}).structure;
    for (const std::string& name : csp_compilers) {
      INFO(name << " on a flat " << n << " x " << n);
      const CompileResult result = run_compiler(compiler_named(name), s);
      REQUIRE(result.status == CompileStatus::map);
      CHECK(result.statistics.failures == 0);
    }
  }
}

TEST_CASE("generated families: random buildable compiled, rafts and random unbuildable proved",
          "[csp-compilers]") {
  for (const std::string& name : csp_compilers) {
    INFO(name);
    const Compiler& c = compiler_named(name);
    for (const std::uint32_t n : {4u, 9u, 16u, 25u})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Structure s = generate(Family::random_buildable, {n, seed, 7}).structure;
        CHECK(run_compiler(c, s).status == CompileStatus::map);
      }
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Structure s = generate(Family::random_unbuildable, {5, seed, 4}).structure;
      const CompileResult result = run_compiler(c, s);
      CHECK(result.status == CompileStatus::unbuildable);
      CHECK_THAT(result.reason, Catch::Contains("Sec."));
    }
    for (const std::uint32_t n : {5u, 8u, 12u}) {
      const Structure raft = generate(Family::rafts, {n, 1, 7}).structure;
      const CompileResult result = run_compiler(c, raft);
      CHECK(result.status == CompileStatus::unbuildable);
      CHECK_THAT(result.reason, Catch::Contains("exhaustive search"));
    }
  }
}

TEST_CASE("the no-cycle propagator forbids the edge closing a unit square", "[csp-compilers]") {
  // Counts of the exhaustive search on the 12 x 12 raft (seed 1); with the cycle check only
  // rejecting, Edge-CSP took 75841 nodes / 37921 failures and Location-CSP 26817 / 14535.
  const Structure raft = generate(Family::rafts, {12, 1, 7}).structure;
  const std::pair<std::string, std::pair<std::uint64_t, std::uint64_t>> expected[] = {
      {"edge-csp", {22113, 11057}}, {"location-csp", {2564, 1311}}};
  for (const auto& [name, counts] : expected) {
    INFO(name);
    const CompileResult result = run_compiler(compiler_named(name), raft);
    CHECK(result.status == CompileStatus::unbuildable);
    CHECK(result.statistics.nodes == counts.first);
    CHECK(result.statistics.failures == counts.second);
  }
}

TEST_CASE("node and time limits and cancellation give undecided, never a wrong verdict",
          "[csp-compilers]") {
  // A flat 10 x 10 square whose bottom-right 2 x 2 corner is walled off by holes except for one
  // entrance: a cut vertex, so unbuildable, but both searches only fail inside the pocket, which
  // they reach last, and then backtrack through the rest (millions of nodes).
  const Structure pocket = parse(
      "1S 1 1 1 1 1 1 1 1 1E\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n"
      "1  1 1 1 1 1 1 1 . .\n"
      "1  1 1 1 1 1 1 . 1 1\n"
      "1  1 1 1 1 1 1 1 1 1\n");
  for (const std::string& name : csp_compilers) {
    INFO(name);
    const Compiler& c = compiler_named(name);
    CompileOptions nodes;
    nodes.node_limit = 200;
    const CompileResult by_nodes = run_compiler(c, pocket, nodes);
    CHECK(by_nodes.status == CompileStatus::undecided);
    CHECK(by_nodes.statistics.nodes == 200);
    CHECK_THAT(by_nodes.reason, Catch::Contains("node limit of 200 reached"));

    CompileOptions time;
    // Progress is reported at most every 0.2 s: a limit well past that leaves room for a busy
    // machine to deschedule the test for a while and still see a report.
    time.time_limit_seconds = 1.0;
    std::uint64_t progress_reports = 0;
    time.progress = [&](const CompileProgress& p) {
      ++progress_reports;
      CHECK_THAT(std::string(p.phase), Catch::Contains("search"));
    };
    const CompileResult by_time = run_compiler(c, pocket, time);
    CHECK(by_time.status == CompileStatus::undecided);
    CHECK_THAT(by_time.reason, Catch::Contains("time limit of 1 s reached"));
    CHECK(by_time.statistics.seconds < 3.0);
    CHECK(progress_reports > 0);

    std::atomic<bool> cancel{true};
    CompileOptions cancelled;
    cancelled.cancel = &cancel;
    const CompileResult by_cancel = run_compiler(c, pocket, cancelled);
    CHECK(by_cancel.status == CompileStatus::undecided);
    CHECK_THAT(by_cancel.reason, Catch::Contains("cancelled"));

    // A time limit shorter than building the model: undecided at once, saying so.
    CompileOptions instant;
    instant.time_limit_seconds = 1e-9;
    const CompileResult unbuilt =
        run_compiler(c, generate(Family::flat, {60, 1, 7}).structure, instant);
    CHECK(unbuilt.status == CompileStatus::undecided);
    CHECK_THAT(unbuilt.reason, Catch::Contains("while building the model"));

    // A memory limit below what the process already holds: undecided, naming the limit.
    CompileOptions memory;
    memory.memory_limit_kb = 1024;
    const CompileResult by_memory = run_compiler(c, pocket, memory);
    CHECK(by_memory.status == CompileStatus::undecided);
    CHECK_THAT(by_memory.reason, Catch::Contains("memory limit of 1 MB reached"));
  }
  // Small node limits on small structures: undecided or right, never wrong.
  Random random(7);
  for (int k = 0; k < 400; ++k) {
    CompileOptions options;
    options.node_limit = 1 + static_cast<std::uint64_t>(k % 12);
    const std::string problem = disagreement(random_structure(random, 3, 3, 8), options, true);
    REQUIRE(problem == "");
  }
}

TEST_CASE("statistics: nodes, failures and the cycle check's work", "[csp-compilers]") {
  const Structure s = parse("1S 1 1 1 1\n2 1 1 1 1\n3 3 1 2 1\n3 3 3 3 1E\n");
  for (const std::string& name : csp_compilers) {
    const CompileResult result = run_compiler(compiler_named(name), s);
    CHECK(result.statistics.nodes > 0);
    bool has_cycle_statistics = false;
    for (const auto& [key, value] : result.statistics.extra)
      has_cycle_statistics = has_cycle_statistics || key == "cycle_check_searches";
    CHECK(has_cycle_statistics);
  }
}
