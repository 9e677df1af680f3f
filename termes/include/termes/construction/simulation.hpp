// The multi-robot construction simulator of Sec. 8 (Deng, Hua, Napp, Petersen), with the
// attachment rule of Werfel, Petersen, Nagpal 2014 (Science): robots enter at the start with a
// brick, walk the map by its transition probabilities, attach where the rule allows and leave at
// an exit. The rules, the spacing rule and deadlock detection: docs/simulation.md, "The
// simulator". Deterministic: the same structure, map, options and seed give the same result
// everywhere (termes::Random, IEEE double arithmetic in a fixed order).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

struct SimulationProgress {
  std::uint64_t steps = 0;
  std::uint64_t bricks_attached = 0;
  std::uint64_t bricks_total = 0;
};

// One action that changed the state of a construction, as SimulationOptions::on_action reports
// it; the events of a run replay it exactly (termes/construction/replay.hpp records them).
struct SimulationAction {
  enum class Kind : std::uint8_t {
    enter,   // the robot entered at the start, carrying a brick
    move,    // it walked from `from` to `to`, a neighbouring location
    attach,  // it attached its brick at `to`
    leave,   // it left at the exit `to`
  };
  Kind kind = Kind::enter;
  std::uint64_t step = 0;   // from 1
  std::uint32_t robot = 0;  // from 0
  Index from = no_index;    // move: where the robot was; otherwise the same as `to`
  Index to = no_index;
  bool carried_brick = false;  // before the action; on leaving, a wasted trip
};

// Which robots the spacing rule keeps a robot away from.
enum class SpacingRule {
  // A robot does not move onto or next to a robot that is ahead of it: at a later location in a
  // fixed topological order of the map (robots outside are behind everyone). Robots it leaves
  // behind do not stop it; TERMES robots sense what is in front of them (Werfel et al. 2014).
  // Some robot can always act, so a valid map never deadlocks. The default.
  yield_to_robots_ahead,
  // A robot does not move next to any other robot, the rule read literally. Where two paths
  // merge, two robots diagonal to the merge location each wait for the other forever: valid maps
  // deadlock (detected and reported).
  strict,
};
const char* to_string(SpacingRule rule);

struct SimulationOptions {
  std::uint32_t robots = 5;
  std::uint64_t seed = 1;
  // Give up after this many steps (outcome step_limit); 0: no limit.
  std::uint64_t max_steps = 1'000'000'000;
  // Give up after this many seconds of wall time (outcome time_limit); 0: no limit. The clock
  // is read every 1024 steps.
  double time_limit_seconds = 0;
  // Use the map's transition probabilities if it has any (true), or the uniform baseline
  // (every traversable child equally likely) regardless (false).
  bool use_map_probabilities = true;
  SpacingRule spacing = SpacingRule::yield_to_robots_ahead;
  // Called every 65,536 steps; may be empty.
  std::function<void(const SimulationProgress&)> progress;
  // Re-planning as construction proceeds (Sec. 8, future work: weight locations by the bricks
  // they still need). After every `replan_every_bricks` attached bricks, `replan` gets the
  // current height of every cell and a copy of the map with the probabilities in use; if it
  // returns true, robots use the probabilities it stored in that map from then on. 0 or empty:
  // never.
  std::uint64_t replan_every_bricks = 0;
  std::function<bool(std::span<const Height> heights, Map& map)> replan;
  // Called for every action that changes the state, in the order robots act; may be empty.
  // Watching changes nothing: the same seed gives the same run with or without it.
  std::function<void(const SimulationAction&)> on_action;
};

enum class SimulationOutcome {
  completed,   // every location reached its target height
  deadlock,    // provably stuck: see SimulationResult::deadlock_report
  step_limit,  // max_steps reached first
  time_limit,  // time_limit_seconds reached first
};
const char* to_string(SimulationOutcome outcome);

struct SimulationResult {
  SimulationOutcome outcome = SimulationOutcome::step_limit;
  std::uint64_t steps = 0;         // steps taken (to completion, if completed)
  std::uint64_t trips = 0;         // robots that left at an exit
  std::uint64_t wasted_trips = 0;  // of which still carried their brick
  std::uint64_t bricks_attached = 0;
  std::uint64_t replans = 0;           // times `replan` changed the probabilities
  std::vector<Height> heights;         // final height of every cell (0 for non-locations)
  std::vector<Index> robot_locations;  // where each robot is at the end (no_index: outside)
  std::string deadlock_report;         // for a deadlock: why, and where the robots are
};

// Runs one construction. The structure must be well formed (std::invalid_argument otherwise)
// and the map of the same grid size; the map need not be valid (invalid maps may deadlock).
// Transition probabilities are taken per edge from the map (see use_map_probabilities); edges
// that are not traversable at target height are never taken.
SimulationResult simulate_construction(const Structure& structure, const Map& map,
                                       const SimulationOptions& options = {});

}  // namespace termes
