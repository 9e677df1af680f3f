// Visiting probabilities and the Sec. 8 objective: exact values on hand-made maps, an independent
// recursive checker, and the adjoint gradient against finite differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "termes/construction/construction_quality.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/probability_check.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"

using namespace termes;

namespace {

// Every edge east or south (valid for the square families with start top-left, exit bottom-right).
Map east_south(const Structure& s) {
  Map map(s);
  for_each_adjacent_pair(s, [&](Index a, Index b) { map.set_edge(a, b); });
  return map;
}

double visiting_of(const TransitionGraph& graph, const std::vector<double>& visiting,
                   const Structure& s, std::uint32_t row, std::uint32_t col) {
  return visiting[graph.node_of(s.index(row, col))];
}

// Independent checker: P_i by memoised recursion over the map's parents, straight from the
// definition of Sec. 8, with p read from a function of (tail, head) cells.
std::vector<double> visiting_by_recursion(const Structure& s, const Map& map,
                                          const std::function<double(Index, Index)>& p) {
  std::vector<double> memo(s.cell_count(), -1.0);
  std::function<double(Index)> visit = [&](Index i) -> double {
    if (memo[i] >= 0) return memo[i];
    double sum = s.is_start(i) ? 1.0 : 0.0;
    for (const Direction d : all_directions) {
      const Index j = s.neighbour(i, d);
      if (j != no_index && map.points(j, i) && s.traversable(j, i)) sum += visit(j) * p(j, i);
    }
    return memo[i] = sum;
  };
  std::vector<double> by_cell(s.cell_count(), 0.0);
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.is_location(i)) by_cell[i] = visit(i);
  return by_cell;
}

// Random feasible probabilities (every edge at least 0.05).
TransitionProbabilities random_probabilities(const TransitionGraph& graph, std::uint64_t seed) {
  Random random(seed);
  TransitionProbabilities p(graph.edge_count());
  for (std::size_t v = 0; v < graph.node_count(); ++v) {
    const std::size_t begin = graph.first_edge(v), degree = graph.out_degree(v);
    double sum = 0;
    for (std::size_t e = begin; e < begin + degree; ++e)
      sum += p[e] = 0.05 + static_cast<double>(random.below(1000)) / 1000.0;
    for (std::size_t e = begin; e < begin + degree; ++e) p[e] /= sum;
  }
  return p;
}

}  // namespace

TEST_CASE("uniform visiting probabilities on a flat 3 x 3 map are binomial", "[probabilities]") {
  const Structure s = generate(Family::flat, {3, 1, 7}).structure;
  const Map map = east_south(s);
  const TransitionGraph graph(s, map);
  REQUIRE(graph.node_count() == 9);
  REQUIRE(graph.edge_count() == 12);
  CHECK(graph.location(graph.start_node()) == s.start());
  const auto p = uniform_transition_probabilities(graph);
  const auto visiting = visiting_probabilities(graph, p);
  const double expected[3][3] = {{1, 0.5, 0.25}, {0.5, 0.5, 0.5}, {0.25, 0.5, 1}};
  for (std::uint32_t r = 0; r < 3; ++r)
    for (std::uint32_t c = 0; c < 3; ++c)
      CHECK(visiting_of(graph, visiting, s, r, c) == Approx(expected[r][c]).margin(1e-15));
  // Map distances to the exit are Manhattan distances here.
  for (std::uint32_t r = 0; r < 3; ++r)
    for (std::uint32_t c = 0; c < 3; ++c)
      CHECK(graph.exit_distance()[graph.node_of(s.index(r, c))] == 4 - r - c);
  // Levels {(0,2),(1,1),(2,0)} = {1/4, 1/2, 1/4}: J = 2 (1/12)^2 + (1/6)^2 = 1/24; the others
  // are already equal.
  const VisitingObjective objective(graph, unit_demand(graph));
  CHECK(objective.value(p) == Approx(1.0 / 24).epsilon(1e-12));
}

TEST_CASE("given transition probabilities give the exact sums", "[probabilities]") {
  const Structure s = generate(Family::flat, {3, 1, 7}).structure;
  Map map = east_south(s);
  // The start goes east with 0.3; (0,1) goes east with 2/3; (1,1) goes east with 0.5.
  map.set_probability(s.index(0, 0), s.index(0, 1), 0.3);
  map.set_probability(s.index(0, 0), s.index(1, 0), 0.7);
  map.set_probability(s.index(0, 1), s.index(0, 2), 2.0 / 3);
  map.set_probability(s.index(0, 1), s.index(1, 1), 1.0 / 3);
  map.set_probability(s.index(1, 0), s.index(1, 1), 0.5);
  map.set_probability(s.index(1, 0), s.index(2, 0), 0.5);
  map.set_probability(s.index(1, 1), s.index(1, 2), 0.5);
  map.set_probability(s.index(1, 1), s.index(2, 1), 0.5);
  map.set_probability(s.index(0, 2), s.index(1, 2), 1.0);  // the single ways on
  map.set_probability(s.index(1, 2), s.index(2, 2), 1.0);
  map.set_probability(s.index(2, 0), s.index(2, 1), 1.0);
  map.set_probability(s.index(2, 1), s.index(2, 2), 1.0);
  const TransitionGraph graph(s, map);
  const auto p = transition_probabilities_of(graph, map);
  CHECK(constraint_violation(graph, p, 0.01) < 1e-15);
  const auto visiting = visiting_probabilities(graph, p);
  CHECK(visiting_of(graph, visiting, s, 0, 1) == Approx(0.3));
  CHECK(visiting_of(graph, visiting, s, 0, 2) == Approx(0.2));
  CHECK(visiting_of(graph, visiting, s, 1, 0) == Approx(0.7));
  CHECK(visiting_of(graph, visiting, s, 1, 1) == Approx(0.1 + 0.35));
  CHECK(visiting_of(graph, visiting, s, 2, 0) == Approx(0.35));
  CHECK(visiting_of(graph, visiting, s, 1, 2) == Approx(0.2 + 0.225));
  CHECK(visiting_of(graph, visiting, s, 2, 1) == Approx(0.35 + 0.225));
  CHECK(visiting_of(graph, visiting, s, 2, 2) == Approx(1.0));

  Map copy = east_south(s);
  store_transition_probabilities(graph, p, copy);
  CHECK(copy == map);
}

TEST_CASE("edges too steep to walk carry no probability", "[probabilities]") {
  // (0,2) at height 4 is two above both neighbours: unreachable, and (0,1) has one way on.
  const Structure s = parse_structure("1S 2 4\n1 1 2E\n", "steep");
  const Map map = east_south(s);
  const TransitionGraph graph(s, map);
  CHECK(graph.edge_count() == 5);
  CHECK(graph.out_degree(graph.node_of(s.index(0, 1))) == 1);
  CHECK(graph.exit_distance()[graph.node_of(s.index(0, 2))] == TransitionGraph::unreachable);
  const auto visiting = visiting_probabilities(graph, uniform_transition_probabilities(graph));
  CHECK(visiting_of(graph, visiting, s, 0, 2) == 0.0);
  CHECK(visiting_of(graph, visiting, s, 1, 1) == Approx(1.0));
  CHECK(visiting_of(graph, visiting, s, 1, 2) == Approx(1.0));
  CHECK(largest_feasible_min_probability(graph) == Approx(0.5));
}

TEST_CASE("a cycle of traversable edges is refused with its location", "[probabilities]") {
  const Structure s = parse_structure("1S 1\n1 1E\n", "cycle");
  Map map(s);
  map.set_edge(s.index(0, 0), s.index(0, 1));
  map.set_edge(s.index(0, 1), s.index(1, 1));
  map.set_edge(s.index(1, 1), s.index(1, 0));
  map.set_edge(s.index(1, 0), s.index(0, 0));
  try {
    const TransitionGraph graph(s, map);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("cycle through ("));
  }
}

TEST_CASE("visiting probabilities match the recursive definition on generated maps",
          "[probabilities]") {
  for (std::uint32_t size : {2u, 5u, 9u, 16u})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const GeneratedStructure g = generate(Family::random_buildable, {size, seed, 5});
      const TransitionGraph graph(g.structure, *g.witness);
      const auto p = random_probabilities(graph, seed * 31 + size);
      const auto visiting = visiting_probabilities(graph, p);
      const auto by_cell = visiting_probabilities_by_cell(graph, visiting);
      Map with_p = *g.witness;
      store_transition_probabilities(graph, p, with_p);
      const auto expected = visiting_by_recursion(
          g.structure, with_p, [&](Index a, Index b) { return with_p.probability(a, b); });
      for (Index i = 0; i < g.structure.cell_count(); ++i)
        CHECK(by_cell[i] == Approx(expected[i]).margin(1e-13));
      // Every trip ends at an exit exactly once (a valid map reaches an exit from everywhere).
      double at_exits = 0;
      for (const std::size_t x : graph.exit_nodes()) at_exits += visiting[x];
      CHECK(at_exits == Approx(1.0).margin(1e-12));
    }
}

TEST_CASE("the adjoint gradient equals central finite differences", "[probabilities]") {
  for (const bool height_aware : {false, true})
    for (std::uint64_t seed : {4u, 5u}) {
      const GeneratedStructure g = generate(Family::random_buildable, {7, seed, 4});
      const TransitionGraph graph(g.structure, *g.witness);
      const VisitingObjective objective(
          graph, height_aware ? remaining_brick_demand(graph, g.structure) : unit_demand(graph));
      auto p = random_probabilities(graph, seed);
      std::vector<double> gradient(graph.edge_count());
      const double value = objective.value_and_gradient(p, gradient);
      CHECK(value == Approx(objective.value(p)).epsilon(1e-13));
      constexpr double h = 1e-6;
      for (std::size_t e = 0; e < graph.edge_count(); ++e) {
        const double saved = p[e];
        p[e] = saved + h;
        const double up = objective.value(p);
        p[e] = saved - h;
        const double down = objective.value(p);
        p[e] = saved;
        CHECK(gradient[e] == Approx((up - down) / (2 * h)).margin(1e-8));
      }
    }
}

TEST_CASE("the height-aware objective equalises visits per needed brick", "[probabilities]") {
  // On a flat structure of height 2 every location needs 2 bricks: q = P / 2, J is a quarter.
  const Structure s = parse_structure("2S 2 2\n2 2 2\n2 2 2E\n", "flat2");
  const Map map = east_south(s);
  const TransitionGraph graph(s, map);
  const auto p = uniform_transition_probabilities(graph);
  const VisitingObjective plain(graph, unit_demand(graph));
  const VisitingObjective per_brick(graph, remaining_brick_demand(graph, s));
  CHECK(per_brick.value(p) == Approx(plain.value(p) / 4));
  // Finished locations drop out: with (1,1) built, its level has two equal members left.
  std::vector<Height> built(s.cell_count(), 0);
  built[s.index(1, 1)] = 2;
  const VisitingObjective partly(graph, remaining_brick_demand(graph, s, built));
  CHECK(partly.demand()[graph.node_of(s.index(1, 1))] == 0.0);
  CHECK(partly.value(p) == Approx(0.0).margin(1e-15));
}

TEST_CASE("check_probabilities finds every kind of problem and counts beyond the listed ones",
          "[probabilities]") {
  // 3 x 3 flat, every edge east or south: every location but the exit has traversable children.
  const Structure s = parse_structure("1S 1 1\n1 1 1\n1 1 1E\n", "flat.txt");
  Map map = east_south(s);
  CHECK_FALSE(check_probabilities(s, map).has_probabilities);
  CHECK(check_probabilities(s, map).ok());
  const TransitionGraph graph(s, map);
  store_transition_probabilities(graph, uniform_transition_probabilities(graph), map);
  const ProbabilityReport uniform = check_probabilities(s, map);
  CHECK(uniform.has_probabilities);
  CHECK(uniform.ok());

  Map broken = map;
  broken.set_probability(s.index(0, 0), s.index(0, 1), -0.5);  // only possible in code
  broken.set_probability(s.index(1, 1), s.index(1, 2), 0.0);   // and (1,1) sums to 0.5
  broken.set_probability(s.index(2, 0), s.index(2, 1), 0.9);   // its only child
  ProbabilityCheckOptions options;
  options.max_listed = 2;
  const ProbabilityReport report = check_probabilities(s, broken, options);
  CHECK(report.total() == 4);
  using Kind = ProbabilityProblemKind;
  CHECK(report.counts[static_cast<std::size_t>(Kind::not_a_number)] == 1);
  CHECK(report.counts[static_cast<std::size_t>(Kind::zero)] == 1);
  CHECK(report.counts[static_cast<std::size_t>(Kind::wrong_sum)] == 2);
  REQUIRE(report.problems.size() == 2);
  CHECK(report.lines().front() ==
        "probabilities at (0,0): -0.5 for the edge to (0,1) is not a probability");
  CHECK(report.problems[1].location == Cell{1, 1});
  CHECK(report.summary() == "probabilities: 4 problems (1 not a probability, 1 zero, 2 wrong sum)");
  // A sum within the tolerance is fine.
  Map close = map;
  close.set_probability(s.index(2, 0), s.index(2, 1), 1.0 - 1e-9);
  CHECK(check_probabilities(s, close).ok());
}

TEST_CASE("construction_quality: the bottleneck estimate on a hand-made map",
          "[probabilities][quality]") {
  // 2 x 2 flat, start (0,0), exit (1,1), both paths: P = 1, 1/2, 1/2, 1 under uniform choices.
  const Structure s = parse_structure("1S 1\n1 1E\n", "square.txt");
  const Map map = east_south(s);
  const TransitionGraph graph(s, map);
  const ConstructionQuality q =
      construction_quality(graph, s, uniform_transition_probabilities(graph), 2);
  CHECK(q.smallest_visiting == Approx(0.5));
  CHECK((q.rarest_location == s.index(0, 1) || q.rarest_location == s.index(1, 0)));
  CHECK(q.expected_trip_length == Approx(3.0));
  CHECK(q.estimated_trips == Approx(4.0));  // the 4 bricks; h / P is at most 2
  CHECK(q.estimated_steps == Approx(4.0 * 3.0 / 2));
  // Forcing every robot east makes (1,0) unreachable: no finite estimate.
  TransitionProbabilities east(graph.edge_count(), 0.0);
  for (std::size_t e = 0; e < graph.edge_count(); ++e) {
    const Index tail = graph.location(graph.edge_tail(e)),
                head = graph.location(graph.edge_head(e));
    east[e] = tail == s.index(0, 0) ? (head == s.index(0, 1) ? 1.0 : 0.0) : 1.0;
  }
  const ConstructionQuality forced = construction_quality(graph, s, east, 2);
  CHECK(forced.smallest_visiting == 0);
  CHECK(forced.rarest_location == s.index(1, 0));
  CHECK(std::isinf(forced.estimated_steps));
}

TEST_CASE("assess_construction optimises small structures only, and optimising helps",
          "[probabilities][quality]") {
  // Random-buildable 15 x 15 (seed 5, heights 1-3) with its generator's map: the Sec. 8
  // experiment, where optimised probabilities build about 125 times faster in the simulator.
  const GeneratedStructure g = generate(Family::random_buildable, {15, 5, 3});
  const ConstructionAssessment a = assess_construction(g.structure, *g.witness);
  REQUIRE(a.optimised.has_value());
  CHECK(a.uniform.smallest_visiting == Approx(std::pow(2.0, -14)).epsilon(1e-6));
  CHECK(a.optimised->smallest_visiting > 0.05);
  CHECK(a.optimised_objective < a.uniform_objective / 1000);
  CHECK(a.optimised->estimated_steps * 50 < a.uniform.estimated_steps);
  const std::string line = describe(a, g.structure);
  CHECK_THAT(line, Catch::StartsWith("construction (5 robots): uniform: smallest P_i 6.1e-05 at "));
  CHECK_THAT(line, Catch::Contains("; optimised (J 1.41 -> "));
  AssessmentOptions no_optimisation;
  no_optimisation.optimise_up_to_locations = 100;
  CHECK_FALSE(assess_construction(g.structure, *g.witness, no_optimisation).optimised);
}

TEST_CASE("uniform_construction_quality agrees with the TransitionGraph computation",
          "[probabilities][quality]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const GeneratedStructure g = generate(Family::random_buildable, {12, seed, 4});
    const TransitionGraph graph(g.structure, *g.witness);
    const ConstructionQuality by_graph =
        construction_quality(graph, g.structure, uniform_transition_probabilities(graph), 3);
    const ConstructionQuality direct = uniform_construction_quality(g.structure, *g.witness, 3);
    CHECK(direct.smallest_visiting == Approx(by_graph.smallest_visiting).epsilon(1e-12));
    CHECK(direct.expected_trip_length == Approx(by_graph.expected_trip_length).epsilon(1e-12));
    CHECK(direct.estimated_steps == Approx(by_graph.estimated_steps).epsilon(1e-12));
  }
}
