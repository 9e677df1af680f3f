// How quickly robots can be expected to build a structure along a map (Sec. 8), computed from
// the visiting probabilities alone, without simulating: cheap enough for every map a compiler
// returns (one sparse triangular solve, O(locations)).
//
// A robot enters at the start with one brick and walks the map to an exit, visiting location i
// with probability P_i (probabilities.hpp). It visits sum_i P_i locations per trip, so that many
// steps. Location i needs h_i bricks, one per visit at most, so it needs at least h_i / P_i
// trips in expectation; and the structure needs at least one trip per brick. The estimate
//     trips ~ max(bricks, max_i h_i / P_i),   steps ~ trips * (sum_i P_i) / robots
// is the bottleneck location's demand, spread over robots walking in parallel. How well it
// predicts the simulator is measured in docs/results.md ("Construction quality").
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// probabilities.hpp (Eigen): only the callers that build one need it.
class TransitionGraph;

struct ConstructionQuality {
  double smallest_visiting = 0;      // min_i P_i over the locations
  Index rarest_location = no_index;  // where it is reached
  double expected_trip_length = 0;   // sum_i P_i: locations visited (steps walked) per trip
  double estimated_trips = 0;        // max(bricks, max_i h_i / P_i)
  double estimated_steps = 0;        // estimated_trips * expected_trip_length / robots
};

// The measures for transition probabilities p of `graph` (built from `structure` and a valid
// map), with `robots` robots. A location the start never reaches (P_i = 0) makes the estimates
// infinite.
ConstructionQuality construction_quality(const TransitionGraph& graph, const Structure& structure,
                                         std::span<const double> transition,
                                         std::uint32_t robots = 5);

// The same for uniform probabilities, straight on the grid without a TransitionGraph (about a
// third of the time: 0.1 s at 10^6 locations). Throws std::invalid_argument if the traversable
// map edges have a cycle.
ConstructionQuality uniform_construction_quality(const Structure& structure, const Map& map,
                                                 std::uint32_t robots = 5);

// The measures of a map under uniform transition probabilities and, for structures small
// enough, after optimising them as `termes optimize` does (projected gradient).
struct ConstructionAssessment {
  ConstructionQuality uniform;
  double uniform_objective = 0;  // J of Sec. 8 (equal visits per level)
  std::optional<ConstructionQuality> optimised;
  double optimised_objective = 0;
};

struct AssessmentOptions {
  std::uint32_t robots = 5;
  // Optimise only up to this many locations (the projected gradient takes about 1 ms per
  // iteration at 10^4 locations); 0: never.
  std::size_t optimise_up_to_locations = 10'000;
  std::uint64_t optimisation_iterations = 300;
};

// `map` must be valid for `structure` (its traversable edges acyclic).
ConstructionAssessment assess_construction(const Structure& structure, const Map& map,
                                           const AssessmentOptions& options = {});

// One line: "construction (5 robots): uniform: smallest P_i 6.1e-05 at (0,14), trips of 29.0
// locations, about 1.9e+05 steps (per brick: 76.4 trips, 443 steps); optimised (J 1.41 ->
// 1.19e-05): smallest P_i 0.066 at (0,14), ..., about 2.5e+03 steps (per brick: 1 trips, 5.8
// steps)".
std::string describe(const ConstructionAssessment& assessment, const Structure& structure,
                     std::uint32_t robots = 5);

}  // namespace termes
