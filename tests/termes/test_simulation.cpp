// The construction simulator of Sec. 8: every generated structure with a map gets built exactly,
// with uniform and with optimised probabilities; deadlocks are detected; seeds reproduce runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <stdexcept>

#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

void require_built_exactly(const Structure& s, const SimulationResult& result) {
  INFO(result.deadlock_report);
  REQUIRE(result.outcome == SimulationOutcome::completed);
  REQUIRE(result.heights.size() == s.cell_count());
  for (Index i = 0; i < s.cell_count(); ++i) {
    INFO("cell " << format_cell(s, i));
    CHECK(result.heights[i] == s.height(i));
  }
  CHECK(result.bricks_attached == s.brick_count());
  CHECK(result.wasted_trips <= result.trips);
  // Every attached brick came in on a trip that has ended, or is still on its way out.
  CHECK(result.trips - result.wasted_trips + result.robot_locations.size() >= s.brick_count());
}

Map with_optimised_probabilities(const Structure& s, const Map& map) {
  const TransitionGraph graph(s, map);
  const VisitingObjective objective(graph, unit_demand(graph));
  OptimizationOptions options;
  options.method = OptimizationMethod::projected_gradient;
  options.max_iterations = 200;
  const auto result = optimize_transition_probabilities(
      objective, uniform_transition_probabilities(graph), options);
  Map out = map;
  store_transition_probabilities(graph, result.transition, out);
  return out;
}

// Start (1,1), exit (0,1); (1,1) -> (1,0) -> (0,0) -> (0,1) and (1,1) -> (0,1). A valid map, but
// a robot on (0,0) and one on the start each need to step next to the other: the strict spacing
// rule freezes them.
struct SpacingTrap {
  Structure structure = parse_structure("2 2E\n2 2S\n", "trap");
  Map map{2, 2};
  SpacingTrap() {
    const auto at = [&](std::uint32_t r, std::uint32_t c) { return structure.index(r, c); };
    map.set_edge(at(1, 1), at(1, 0));
    map.set_edge(at(1, 1), at(0, 1));
    map.set_edge(at(1, 0), at(0, 0));
    map.set_edge(at(0, 0), at(0, 1));
  }
};

}  // namespace

TEST_CASE("every generated structure with a map is built exactly", "[simulation]") {
  for (const Family family : all_families)
    for (std::uint32_t size : {2u, 3u, 5u, 8u})
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        if (size < minimum_size(family)) continue;
        const GeneratedStructure g = generate(family, {size, seed, 5});
        if (!g.witness) continue;  // unbuildable families have no map to simulate
        for (const std::uint32_t robots : {1u, 3u, 5u})
          for (const bool optimised : {false, true}) {
            INFO(to_string(family) << " size " << size << " seed " << seed << " robots " << robots
                                   << (optimised ? " optimised" : " uniform"));
            const Map map =
                optimised ? with_optimised_probabilities(g.structure, *g.witness) : *g.witness;
            SimulationOptions options;
            options.robots = robots;
            options.seed = seed * 100 + robots;
            require_built_exactly(g.structure, simulate_construction(g.structure, map, options));
          }
      }
}

TEST_CASE("a 15 x 15 random structure is built by 5 robots", "[simulation]") {
  const GeneratedStructure g = generate(Family::random_buildable, {15, 7, 4});
  SimulationOptions options;
  options.seed = 11;
  const SimulationResult result = simulate_construction(g.structure, *g.witness, options);
  require_built_exactly(g.structure, result);
  CHECK(result.steps > g.structure.brick_count() / options.robots);
}

TEST_CASE("the same seed gives the same construction", "[simulation]") {
  const GeneratedStructure g = generate(Family::random_buildable, {8, 4, 5});
  SimulationOptions options;
  options.robots = 4;
  options.seed = 42;
  const SimulationResult a = simulate_construction(g.structure, *g.witness, options);
  const SimulationResult b = simulate_construction(g.structure, *g.witness, options);
  CHECK(a.steps == b.steps);
  CHECK(a.trips == b.trips);
  CHECK(a.wasted_trips == b.wasted_trips);
  CHECK(a.robot_locations == b.robot_locations);
  options.seed = 43;
  const SimulationResult c = simulate_construction(g.structure, *g.witness, options);
  CHECK((c.steps != a.steps || c.trips != a.trips));
}

TEST_CASE("the strict spacing rule can freeze robots: reported as a deadlock", "[simulation]") {
  const SpacingTrap trap;
  REQUIRE(validate_map(trap.structure, trap.map).valid());
  int deadlocks = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimulationOptions options;
    options.robots = 2;
    options.seed = seed;
    options.spacing = SpacingRule::strict;
    const SimulationResult result = simulate_construction(trap.structure, trap.map, options);
    if (result.outcome == SimulationOutcome::completed) {
      require_built_exactly(trap.structure, result);
      continue;
    }
    REQUIRE(result.outcome == SimulationOutcome::deadlock);
    ++deadlocks;
    CHECK_THAT(result.deadlock_report, Catch::Contains("no robot can act"));
    CHECK_THAT(result.deadlock_report, Catch::Contains("too close to a robot"));
    // Frozen as described: one robot on (0,0), the other on the start (1,1).
    std::vector<Index> where = result.robot_locations;
    std::sort(where.begin(), where.end());
    CHECK(where == std::vector<Index>{trap.structure.index(0, 0), trap.structure.index(1, 1)});
  }
  CHECK(deadlocks > 0);
  // One robot alone never deadlocks there, nor do robots that yield only to robots ahead.
  SimulationOptions alone;
  alone.robots = 1;
  alone.spacing = SpacingRule::strict;
  require_built_exactly(trap.structure, simulate_construction(trap.structure, trap.map, alone));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimulationOptions options;
    options.robots = 2;
    options.seed = seed;
    require_built_exactly(trap.structure, simulate_construction(trap.structure, trap.map, options));
  }
}

TEST_CASE("a map on which no brick can ever be attached is reported as a deadlock",
          "[simulation]") {
  // A directed cycle (0,0) -> (0,1) -> (1,1) -> (1,0) -> (0,0): each of its locations waits for a
  // parent to grow first (Werfel's rule), so nothing is ever built; robots keep wasting trips.
  const Structure s = parse_structure("1S 1 1E\n1 1 1\n", "cycle");
  Map map(s);
  const auto at = [&](std::uint32_t r, std::uint32_t c) { return s.index(r, c); };
  map.set_edge(at(0, 0), at(0, 1));
  map.set_edge(at(0, 1), at(1, 1));
  map.set_edge(at(1, 1), at(1, 0));
  map.set_edge(at(1, 0), at(0, 0));
  map.set_edge(at(0, 1), at(0, 2));
  map.set_edge(at(1, 1), at(1, 2));
  map.set_edge(at(1, 2), at(0, 2));
  SimulationOptions options;
  options.robots = 1;
  const SimulationResult result = simulate_construction(s, map, options);
  CHECK(result.outcome == SimulationOutcome::deadlock);
  CHECK(result.bricks_attached == 0);
  CHECK(result.wasted_trips > 0);
  CHECK_THAT(result.deadlock_report, Catch::Contains("no brick can be attached any more"));
}

TEST_CASE("re-planning with the bricks still needed keeps the construction exact", "[simulation]") {
  const GeneratedStructure g = generate(Family::random_buildable, {8, 2, 5});
  const TransitionGraph graph(g.structure, *g.witness);
  std::uint64_t calls = 0;
  SimulationOptions options;
  options.replan_every_bricks = 10;
  options.replan = [&](std::span<const Height> heights, Map& map) {
    ++calls;
    for (Index i = 0; i < g.structure.cell_count(); ++i) CHECK(heights[i] <= g.structure.height(i));
    // The probabilities in use are handed over: uniform ones, at first.
    const auto current = transition_probabilities_of(graph, map);
    CHECK(constraint_violation(graph, current, 0.01) < 1e-12);
    const VisitingObjective objective(graph, remaining_brick_demand(graph, g.structure, heights));
    OptimizationOptions optimization;
    optimization.method = OptimizationMethod::projected_gradient;
    optimization.max_iterations = 50;
    store_transition_probabilities(
        graph, optimize_transition_probabilities(objective, current, optimization).transition, map);
    return true;
  };
  const SimulationResult result = simulate_construction(g.structure, *g.witness, options);
  require_built_exactly(g.structure, result);
  CHECK(calls == (g.structure.brick_count() - 1) / 10);
  CHECK(result.replans == calls);
}

TEST_CASE("the step limit stops a long construction", "[simulation]") {
  const GeneratedStructure g = generate(Family::random_buildable, {12, 1, 5});
  SimulationOptions options;
  options.max_steps = 10;
  const SimulationResult result = simulate_construction(g.structure, *g.witness, options);
  CHECK(result.outcome == SimulationOutcome::step_limit);
  CHECK(result.steps == 10);
  CHECK_THROWS_AS(simulate_construction(g.structure, Map(3, 3), options), std::invalid_argument);
}

TEST_CASE("watching the actions changes nothing, and the actions rebuild the run",
          "[simulation][replay]") {
  const GeneratedStructure g = generate(Family::random_buildable, {7, 4, 3});
  const Structure& s = g.structure;
  SimulationOptions options;
  options.robots = 4;
  options.seed = 9;
  const SimulationResult unwatched = simulate_construction(s, *g.witness, options);
  std::vector<SimulationAction> actions;
  options.on_action = [&](const SimulationAction& action) { actions.push_back(action); };
  const SimulationResult watched = simulate_construction(s, *g.witness, options);
  require_built_exactly(s, watched);
  CHECK(watched.steps == unwatched.steps);
  CHECK(watched.trips == unwatched.trips);
  CHECK(watched.wasted_trips == unwatched.wasted_trips);
  CHECK(watched.robot_locations == unwatched.robot_locations);

  // Replaying the actions gives the run's heights, trips, wasted trips and robot locations.
  std::vector<Height> heights(s.cell_count(), 0);
  std::vector<Index> at(options.robots, no_index);
  std::vector<bool> carrying(options.robots, false);
  std::uint64_t trips = 0, wasted = 0, last_step = 0;
  for (const SimulationAction& action : actions) {
    REQUIRE(action.step >= last_step);
    REQUIRE(action.step <= watched.steps);
    last_step = action.step;
    const std::uint32_t r = action.robot;
    REQUIRE(r < options.robots);
    REQUIRE(carrying[r] == action.carried_brick);
    switch (action.kind) {
      case SimulationAction::Kind::enter:
        REQUIRE(at[r] == no_index);
        REQUIRE(action.to == s.start());
        at[r] = s.start();
        carrying[r] = true;
        break;
      case SimulationAction::Kind::move: {
        REQUIRE(action.from == at[r]);
        const bool neighbours =
            std::any_of(all_directions.begin(), all_directions.end(),
                        [&](Direction d) { return s.neighbour(at[r], d) == action.to; });
        REQUIRE(neighbours);
        at[r] = action.to;
        break;
      }
      case SimulationAction::Kind::attach:
        REQUIRE(action.to == at[r]);
        ++heights[at[r]];
        carrying[r] = false;
        break;
      case SimulationAction::Kind::leave:
        REQUIRE(s.is_exit(at[r]));
        ++trips;
        wasted += carrying[r];
        at[r] = no_index;
        carrying[r] = false;
        break;
    }
  }
  CHECK(last_step == watched.steps);  // the last brick is attached in the last step
  CHECK(heights == watched.heights);
  CHECK(trips == watched.trips);
  CHECK(wasted == watched.wasted_trips);
  CHECK(at == watched.robot_locations);
}
