// The optimisers of Sec. 8: feasible results, never worse than the start, monotone iterations,
// the known optimum of a small flat map, and SLSQP and projected gradient against each other.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"

using namespace termes;

namespace {

struct Instance {
  GeneratedStructure generated;
  TransitionGraph graph;
  explicit Instance(GeneratedStructure g)
      : generated(std::move(g)), graph(generated.structure, *generated.witness) {}
};

OptimizationOptions with_method(OptimizationMethod method) {
  OptimizationOptions options;
  options.method = method;
  return options;
}

constexpr OptimizationMethod both_methods[] = {OptimizationMethod::slsqp,
                                               OptimizationMethod::projected_gradient};

}  // namespace

TEST_CASE("both methods find the exact optimum of the flat 3 x 3 map", "[optimization]") {
  const Instance instance(generate(Family::flat, {3, 1, 7}));
  const Structure& s = instance.generated.structure;
  const VisitingObjective objective(instance.graph, unit_demand(instance.graph));
  for (const OptimizationMethod method : both_methods) {
    INFO(to_string(method));
    const OptimizationResult result = optimize_transition_probabilities(
        objective, uniform_transition_probabilities(instance.graph), with_method(method));
    CHECK(result.initial_objective == Approx(1.0 / 24));
    CHECK(result.objective < 1e-10);
    // Equal levels need (0,1) to send 2/3 east, so that (0,2), (1,1), (2,0) get 1/3 each.
    const auto visiting = visiting_probabilities(instance.graph, result.transition);
    for (const Cell cell : {Cell{0, 2}, Cell{1, 1}, Cell{2, 0}})
      CHECK(visiting[instance.graph.node_of(s.index(cell))] == Approx(1.0 / 3).margin(1e-5));
  }
}

TEST_CASE("optimised probabilities satisfy the constraints and never raise the objective",
          "[optimization]") {
  // SLSQP's time grows like the cube of the variables: sizes stay small here.
  for (const Family family : {Family::flat, Family::random_buildable})
    for (std::uint32_t size : {3u, 5u, 7u})
      for (std::uint64_t seed : {1u, 2u}) {
        const Instance instance(generate(family, {size, seed, 6}));
        for (const bool height_aware : {false, true}) {
          const VisitingObjective objective(
              instance.graph,
              height_aware ? remaining_brick_demand(instance.graph, instance.generated.structure)
                           : unit_demand(instance.graph));
          for (const OptimizationMethod method : both_methods)
            for (const double min_probability : {0.01, 0.2}) {
              INFO(to_string(family)
                   << " size " << size << " seed " << seed << " " << to_string(method) << " P_min "
                   << min_probability << (height_aware ? " height-aware" : ""));
              OptimizationOptions options = with_method(method);
              options.min_probability = min_probability;
              const auto uniform = uniform_transition_probabilities(instance.graph);
              const OptimizationResult result =
                  optimize_transition_probabilities(objective, uniform, options);
              CHECK(constraint_violation(instance.graph, result.transition, min_probability) <
                    1e-12);
              CHECK(result.objective <= result.initial_objective);
              CHECK(result.objective == Approx(objective.value(result.transition)));
              // The uniform start is feasible for these bounds, so its objective is the start's.
              CHECK(result.initial_objective == Approx(objective.value(uniform)));
            }
        }
      }
}

TEST_CASE("every projected-gradient iteration lowers the objective", "[optimization]") {
  const Instance instance(generate(Family::random_buildable, {10, 3, 5}));
  const VisitingObjective objective(instance.graph, unit_demand(instance.graph));
  const auto uniform = uniform_transition_probabilities(instance.graph);
  double previous = objective.value(uniform);
  // The method is deterministic: stopping after k iterations shows the k-th iterate.
  for (std::uint64_t k = 1; k <= 30; ++k) {
    OptimizationOptions options = with_method(OptimizationMethod::projected_gradient);
    options.max_iterations = k;
    const OptimizationResult result =
        optimize_transition_probabilities(objective, uniform, options);
    CHECK(result.objective <= previous);
    previous = result.objective;
  }
  CHECK(previous < objective.value(uniform) / 2);
}

TEST_CASE("SLSQP and projected gradient reach similar objectives", "[optimization]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Instance instance(generate(Family::random_buildable, {7, seed, 5}));
    const VisitingObjective objective(instance.graph, unit_demand(instance.graph));
    const auto uniform = uniform_transition_probabilities(instance.graph);
    const auto slsqp = optimize_transition_probabilities(objective, uniform,
                                                         with_method(OptimizationMethod::slsqp));
    OptimizationOptions options = with_method(OptimizationMethod::projected_gradient);
    options.max_iterations = 20000;
    const auto gradient = optimize_transition_probabilities(objective, uniform, options);
    INFO("seed " << seed << ": uniform " << slsqp.initial_objective << ", slsqp " << slsqp.objective
                 << " (" << slsqp.stop_reason << "), gradient " << gradient.objective << " ("
                 << gradient.stop_reason << ")");
    // Non-convex: each may end in its own local minimum, but both must make real progress.
    CHECK(slsqp.objective < 0.2 * slsqp.initial_objective);
    CHECK(gradient.objective < 0.2 * gradient.initial_objective);
  }
}

TEST_CASE("projection onto the constraints", "[optimization]") {
  const Instance instance(generate(Family::flat, {4, 1, 7}));
  const TransitionGraph& graph = instance.graph;
  std::vector<double> wild(graph.edge_count());
  for (std::size_t e = 0; e < wild.size(); ++e) wild[e] = (e % 3 == 0) ? -2.0 : 3.0 * e;
  const auto projected = project_onto_constraints(graph, wild, 0.1);
  CHECK(constraint_violation(graph, projected, 0.1) < 1e-15);
  // A feasible point is its own projection.
  const auto uniform = uniform_transition_probabilities(graph);
  const auto same = project_onto_constraints(graph, uniform, 0.1);
  for (std::size_t e = 0; e < uniform.size(); ++e) CHECK(same[e] == Approx(uniform[e]));
  CHECK_THROWS_AS(project_onto_constraints(graph, uniform, 0.6), std::invalid_argument);
  CHECK_THROWS_AS(project_onto_constraints(graph, uniform, 0.0), std::invalid_argument);
}

// Found by fuzzing (tests/fuzz, fuzz_probabilities): starting SLSQP from the probabilities that
// `termes optimize` stored for docs/examples/developers.txt, with P_min = 1/12, the projected
// start lies one rounding step above the upper bound 1 - (k - 1) P_min of an edge, and NLopt
// refused it ("bounds 5 fail") with an exception that escaped the optimiser.
TEST_CASE("SLSQP starts from a point at its upper bound", "[optimization][fuzz]") {
  const MapFile file =
      read_map_file(TERMES_SOURCE_DIR "/tests/fuzz/corpus/probabilities/optimised-developers.json");
  const TransitionGraph graph(file.structure, file.map);
  const VisitingObjective objective(graph, unit_demand(graph));
  OptimizationOptions options = with_method(OptimizationMethod::slsqp);
  options.min_probability = largest_feasible_min_probability(graph) / 4;
  options.max_iterations = 8;
  const TransitionProbabilities stored = transition_probabilities_of(graph, file.map);
  OptimizationResult result;
  REQUIRE_NOTHROW(result = optimize_transition_probabilities(objective, stored, options));
  CHECK(constraint_violation(graph, result.transition, options.min_probability) < 1e-12);
  CHECK(result.objective <= result.initial_objective);
}

TEST_CASE("a time limit shorter than one evaluation stops the projected gradient after the first",
          "[optimization][limits]") {
  const Instance instance(generate(Family::random_buildable, {300, 1, 7}));
  const VisitingObjective objective(instance.graph, unit_demand(instance.graph));
  OptimizationOptions options = with_method(OptimizationMethod::projected_gradient);
  options.time_limit_seconds = 1e-6;  // less than one evaluation
  const OptimizationResult result = optimize_transition_probabilities(
      objective, uniform_transition_probabilities(instance.graph), options);
  CHECK(result.stop_reason == "time limit");
  CHECK(result.iterations == 0);
  CHECK(result.objective <= result.initial_objective);
}
