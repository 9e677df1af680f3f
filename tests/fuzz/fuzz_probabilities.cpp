// libFuzzer harness: transition probabilities (the "probabilities" field of termes-map/1 and
// termes/construction/probabilities.hpp, optimization.hpp, simulation.hpp).
// The input is a map file. Whatever the reader accepts goes through what `termes optimize` and
// `termes simulate` do with it: the transition graph (which refuses only maps whose traversable
// edges have a cycle), the probabilities stored in the map, visiting probabilities, the
// objective and its gradient, the projection onto the constraints, a few optimisation steps, and
// a short simulation (which the CLI runs on invalid maps too, after a warning).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/io/map_json.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

bool all_finite(const std::vector<double>& values) {
  for (const double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// The structure of the graph: a topological numbering, edges grouped by tail and sorted by head.
void check_graph(const Structure& s, const Map& map, const TransitionGraph& graph) {
  fuzz::require(graph.node_count() == s.location_count(), "transition graph misses locations");
  fuzz::require(graph.start_node() < graph.node_count(), "transition graph has no start node");
  fuzz::require(graph.location(graph.start_node()) == s.start(), "start node is not the start");
  fuzz::require(graph.exit_nodes().size() == s.exits().size(), "transition graph misses exits");
  for (std::size_t v = 0; v < graph.node_count(); ++v)
    fuzz::require(graph.node_of(graph.location(v)) == v, "node numbering is not a bijection");
  for (std::size_t e = 0; e < graph.edge_count(); ++e) {
    const std::size_t tail = graph.edge_tail(e), head = graph.edge_head(e);
    fuzz::require(tail < head, "an edge against the topological order");
    fuzz::require(e >= graph.first_edge(tail) && e < graph.first_edge(tail + 1),
                  "an edge outside its tail's range");
    fuzz::require(e == graph.first_edge(tail) || graph.edge_head(e - 1) < head,
                  "edges of a tail not sorted by head");
    const Index from = graph.location(tail), to = graph.location(head);
    fuzz::require(s.traversable(from, to) && map.points(from, to),
                  "a graph edge that is not a traversable map edge");
  }
}

// Transition probabilities and visiting probabilities of any acyclic map.
void check_probabilities(const Structure& s, const Map& map, const TransitionGraph& graph,
                         bool valid) {
  const TransitionProbabilities stored = transition_probabilities_of(graph, map);
  for (const double p : stored)
    fuzz::require(p >= 0 && p <= 1, "a stored probability outside [0, 1]");
  fuzz::require(!std::isnan(constraint_violation(graph, stored, 0.01)), "constraint violation NaN");
  for (const double v : visiting_probabilities(graph, stored))
    fuzz::require(!std::isnan(v), "a visiting probability is NaN");

  const TransitionProbabilities uniform = uniform_transition_probabilities(graph);
  fuzz::require(constraint_violation(graph, uniform, 0) < 1e-12,
                "uniform probabilities infeasible");
  const double largest = largest_feasible_min_probability(graph);
  fuzz::require(largest > 0 && largest <= 1, "largest feasible minimum outside (0, 1]");
  const std::vector<double> visiting = visiting_probabilities(graph, uniform);
  fuzz::require(visiting.size() == graph.node_count(), "one visiting probability per node");
  fuzz::require(all_finite(visiting), "a visiting probability is not finite");
  (void)visiting_probabilities_by_cell(graph, visiting);
  if (!valid) return;

  // A valid map: a robot's walk from the start visits each location at most once and ends at
  // exactly one exit.
  double at_exits = 0;
  for (const double v : visiting)
    fuzz::require(v >= -1e-9 && v <= 1 + 1e-9, "a visiting probability outside [0, 1]");
  for (const std::size_t x : graph.exit_nodes()) at_exits += visiting[x];
  fuzz::require(std::abs(at_exits - 1) < 1e-9, "the exits are not reached with probability 1");
  fuzz::require(std::abs(visiting[graph.start_node()] - 1) < 1e-12, "the start is not visited");

  for (const std::vector<double>& demand : {unit_demand(graph), remaining_brick_demand(graph, s)}) {
    const VisitingObjective objective(graph, demand);
    std::vector<double> gradient(graph.edge_count()), visits(graph.node_count());
    const double value = objective.value_and_gradient(uniform, gradient, visits);
    fuzz::require(std::isfinite(value) && value >= 0, "objective not finite or negative");
    fuzz::require(all_finite(gradient), "gradient not finite");
    fuzz::require(std::abs(objective.value(uniform) - value) <= 1e-12 * (1 + value),
                  "value and value_and_gradient disagree");

    for (const double low : {largest / 2, largest}) {
      const TransitionProbabilities projected = project_onto_constraints(graph, stored, low);
      fuzz::require(constraint_violation(graph, projected, low) < 1e-9,
                    "projection onto the constraints is infeasible");
    }
    if (free_variable_count(graph) > 60) continue;
    for (const OptimizationMethod method :
         {OptimizationMethod::slsqp, OptimizationMethod::projected_gradient}) {
      OptimizationOptions options;
      options.method = method;
      options.min_probability = largest / 4;
      options.max_iterations = 8;
      const OptimizationResult result =
          optimize_transition_probabilities(objective, stored, options);
      fuzz::require(result.transition.size() == graph.edge_count(), "optimiser changed the size");
      fuzz::require(constraint_violation(graph, result.transition, options.min_probability) < 1e-9,
                    "optimiser returned infeasible probabilities");
      fuzz::require(std::isfinite(result.objective) &&
                        result.objective <= result.initial_objective * (1 + 1e-9) + 1e-15,
                    "optimiser made the objective worse");
    }
  }
}

void check_simulation(const Structure& s, const Map& map) {
  for (const SpacingRule spacing : {SpacingRule::yield_to_robots_ahead, SpacingRule::strict}) {
    SimulationOptions options;
    options.robots = spacing == SpacingRule::strict ? 1 : 3;
    options.max_steps = 5000;
    options.spacing = spacing;
    options.seed = 7;
    const SimulationResult result = simulate_construction(s, map, options);
    fuzz::require(result.heights.size() == s.cell_count(), "simulation lost cells");
    std::uint64_t built = 0;
    for (Index i = 0; i < s.cell_count(); ++i) {
      fuzz::require(result.heights[i] <= s.height(i), "simulation built above the target height");
      built += result.heights[i];
    }
    fuzz::require(built == result.bricks_attached, "simulation counted bricks wrong");
    if (result.outcome == SimulationOutcome::completed)
      fuzz::require(built == s.brick_count(), "simulation completed with bricks missing");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  const std::string file_name = "fuzz.json";
  MapFile file;
  try {
    file = parse_map_json(text, file_name);
  } catch (const InputError& error) {
    fuzz::require_position_in_text(error, text, file_name);
    return 0;
  }
  const Structure& s = file.structure;
  const Map& map = file.map;
  if (s.cell_count() > 4096) return 0;  // a long row of zeros: read fine, not worth the time
  const ValidationReport report = validate_map(s, map);
  std::optional<TransitionGraph> graph;
  try {
    graph.emplace(s, map);
  } catch (const std::invalid_argument& e) {
    // Documented: the traversable map edges contain a directed cycle. Then the validator must
    // see a cycle too (among all map edges).
    fuzz::require(report.counts[static_cast<std::size_t>(Property::acyclic)] > 0,
                  std::string("TransitionGraph refused a map without a cycle: ") + e.what());
  }
  if (graph) {
    check_graph(s, map, *graph);
    check_probabilities(s, map, *graph, report.valid());
  }
  check_simulation(s, map);
  return 0;
}
