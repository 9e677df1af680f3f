#include "termes/construction/simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/construction/probabilities.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/random.hpp"

namespace termes {

const char* to_string(SimulationOutcome outcome) {
  switch (outcome) {
    case SimulationOutcome::completed:
      return "completed";
    case SimulationOutcome::deadlock:
      return "deadlock";
    case SimulationOutcome::step_limit:
      return "step-limit";
    case SimulationOutcome::time_limit:
      return "time-limit";
  }
  return "?";
}

const char* to_string(SpacingRule rule) {
  switch (rule) {
    case SpacingRule::yield_to_robots_ahead:
      return "yield-to-robots-ahead";
    case SpacingRule::strict:
      return "strict";
  }
  return "?";
}

namespace {

constexpr std::uint32_t no_robot = ~std::uint32_t{0};
// Steps without a new brick after which (and then every as many steps) the simulator checks
// whether a brick can still be attached anywhere at all.
constexpr std::uint64_t stall_check_interval = 4096;
constexpr std::uint64_t progress_interval = 65536;

// The map edges at one location, fixed for the whole construction.
struct Links {
  std::array<Index, 4> parents{};  // every map parent (Werfel's rule looks at all of them)
  std::array<Index, 4> children{};
  std::array<double, 4> probability{};      // of each child; 0: never taken
  std::array<bool, 4> child_traversable{};  // at target heights
  std::uint8_t parent_count = 0;
  std::uint8_t child_count = 0;
};

struct Robot {
  Index at = no_index;  // no_index: outside, waiting to enter
  bool carrying = false;
};

class Construction {
 public:
  Construction(const Structure& structure, const Map& map, const SimulationOptions& options)
      : started_(std::chrono::steady_clock::now()),
        s_(structure),
        options_(options),
        random_(options.seed),
        links_(structure.cell_count()),
        heights_(structure.cell_count(), 0),
        occupant_(structure.cell_count(), no_robot),
        robots_(options.robots) {
    for (Index i = 0; i < s_.cell_count(); ++i) {
      if (!s_.is_location(i)) continue;
      Links& l = links_[i];
      for (const Direction d : all_directions) {
        const Index n = s_.neighbour(i, d);
        if (n == no_index) continue;
        if (map.points(n, i)) l.parents[l.parent_count++] = n;
        if (map.points(i, n)) {
          l.children[l.child_count] = n;
          l.child_traversable[l.child_count] = s_.traversable(i, n);
          ++l.child_count;
        }
      }
    }
    load_probabilities(map, options.use_map_probabilities && map.has_probabilities());
    if (options.replan && options.replan_every_bricks > 0) {
      planned_map_ = map;
      if (!options.use_map_probabilities || !map.has_probabilities())
        store_probabilities(planned_map_);
    }
    rank_ = topological_rank(map);
    bricks_left_ = structure.brick_count();
    result_.robot_locations.assign(options.robots, no_index);
  }

  SimulationResult run() {
    std::vector<std::uint32_t> order(robots_.size());
    for (std::uint32_t r = 0; r < order.size(); ++r) order[r] = r;
    while (bricks_left_ > 0) {
      if (options_.max_steps > 0 && result_.steps >= options_.max_steps)
        return finish(SimulationOutcome::step_limit);
      if (options_.time_limit_seconds > 0 && (result_.steps & 1023u) == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >=
              options_.time_limit_seconds)
        return finish(SimulationOutcome::time_limit);
      ++result_.steps;
      // Fisher-Yates: every robot acts once per step, in a random order.
      for (std::size_t k = order.size(); k > 1; --k)
        std::swap(order[k - 1], order[random_.below(k)]);
      bool anything_changed = false;
      for (const std::uint32_t r : order) {
        anything_changed |= act(r);
        if (bricks_left_ == 0) return finish(SimulationOutcome::completed);
      }
      if (!anything_changed && !some_robot_can_act()) {
        result_.deadlock_report =
            fmt::format("no robot can act after {} steps:\n{}", result_.steps, describe_robots());
        return finish(SimulationOutcome::deadlock);
      }
      const std::uint64_t idle = result_.steps - last_attachment_step_;
      if (idle > 0 && idle % stall_check_interval == 0)
        if (std::string why = why_no_brick_can_be_attached(); !why.empty()) {
          result_.deadlock_report = fmt::format(
              "no brick can be attached any more after {} steps: "
              "{}\n{}",
              result_.steps, why, describe_robots());
          return finish(SimulationOutcome::deadlock);
        }
      if (options_.progress && result_.steps % progress_interval == 0)
        options_.progress({result_.steps, result_.bricks_attached, s_.brick_count()});
    }
    return finish(SimulationOutcome::completed);
  }

 private:
  // The map's probabilities, or the uniform baseline over traversable children.
  void load_probabilities(const Map& map, bool from_map) {
    for (Index i = 0; i < s_.cell_count(); ++i) {
      Links& l = links_[i];
      std::uint8_t traversable = 0;
      for (std::uint8_t k = 0; k < l.child_count; ++k) traversable += l.child_traversable[k];
      for (std::uint8_t k = 0; k < l.child_count; ++k)
        if (from_map)
          l.probability[k] = map.probability(i, l.children[k]);
        else
          l.probability[k] = l.child_traversable[k] ? 1.0 / traversable : 0.0;
    }
  }
  void store_probabilities(Map& map) const {
    for (Index i = 0; i < s_.cell_count(); ++i)
      for (std::uint8_t k = 0; k < links_[i].child_count; ++k)
        map.set_probability(i, links_[i].children[k], links_[i].probability[k]);
  }
  void replan_if_due() {
    if (!options_.replan || options_.replan_every_bricks == 0 ||
        result_.bricks_attached % options_.replan_every_bricks != 0)
      return;
    if (options_.replan(heights_, planned_map_)) {
      load_probabilities(planned_map_, true);
      ++result_.replans;
    }
  }

  // Werfel et al. 2014, as stated in Sec. 8: see simulation.hpp.
  bool may_take_brick(Index x) const {
    if (heights_[x] >= s_.height(x)) return false;
    const Links& l = links_[x];
    for (std::uint8_t k = 0; k < l.parent_count; ++k) {
      const Index p = l.parents[k];
      if (!(heights_[p] > heights_[x] || heights_[p] == s_.height(p))) return false;
    }
    for (std::uint8_t k = 0; k < l.child_count; ++k)
      if (l.child_traversable[k] && heights_[l.children[k]] != heights_[x]) return false;
    return true;
  }

  bool walkable_now(Index from, Index to) const {
    const Height a = heights_[from], b = heights_[to];
    return (a > b ? a - b : b - a) <= 1;
  }
  bool may_walk(const Links& l, Index from, std::uint8_t k) const {
    return l.probability[k] > 0 && l.child_traversable[k] && walkable_now(from, l.children[k]);
  }

  // Position of every location in a topological order of all map edges (Kahn's algorithm, first
  // in first out); locations on or behind cycles of an invalid map come last, in index order.
  std::vector<std::uint32_t> topological_rank(const Map& map) const {
    const auto map_edge = [&map](Index from, Direction, Index to) { return map.points(from, to); };
    const std::vector<Index> order =
        topological_order_or_cycle(LocationGraph(s_, AnyLocation{}, map_edge)).order;
    std::vector<std::uint32_t> rank(s_.cell_count(), ~std::uint32_t{0});
    for (std::uint32_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
    std::uint32_t next = static_cast<std::uint32_t>(order.size());
    for (Index i = 0; i < s_.cell_count(); ++i)
      if (s_.is_location(i) && rank[i] == ~std::uint32_t{0}) rank[i] = next++;
    return rank;
  }

  // Whether robot `other` keeps robot r from stepping onto or next to its location.
  bool keeps_away(std::uint32_t other, std::uint32_t r) const {
    if (other == no_robot || other == r) return false;
    if (options_.spacing == SpacingRule::strict || robots_[r].at == no_index) return true;
    return rank_[robots_[other].at] > rank_[robots_[r].at];
  }

  // The spacing rule: robot r may step onto `cell` only if no robot it must keep away from is on
  // it or next to it.
  bool spaced(Index cell, std::uint32_t r) const {
    if (occupant_[cell] != no_robot && occupant_[cell] != r) return false;  // one robot each
    for (const Direction d : all_directions) {
      const Index n = s_.neighbour(cell, d);
      if (n != no_index && keeps_away(occupant_[n], r)) return false;
    }
    return true;
  }

  // One action of robot r (see simulation.hpp); true if the state changed.
  bool act(std::uint32_t r) {
    Robot& robot = robots_[r];
    if (robot.at == no_index) {
      if (!spaced(s_.start(), r)) return false;
      robot.at = s_.start();
      robot.carrying = true;
      occupant_[robot.at] = r;
      report(SimulationAction::Kind::enter, r, robot.at, robot.at, false);
      return true;
    }
    const Index x = robot.at;
    if (robot.carrying && may_take_brick(x)) {
      ++heights_[x];
      robot.carrying = false;
      --bricks_left_;
      ++result_.bricks_attached;
      last_attachment_step_ = result_.steps;
      report(SimulationAction::Kind::attach, r, x, x, true);
      if (bricks_left_ > 0) replan_if_due();
      return true;
    }
    if (s_.is_exit(x)) {
      ++result_.trips;
      if (robot.carrying) ++result_.wasted_trips;
      report(SimulationAction::Kind::leave, r, x, x, robot.carrying);
      occupant_[x] = no_robot;
      robot = Robot{};
      return true;
    }
    const Links& l = links_[x];
    double total = 0;
    for (std::uint8_t k = 0; k < l.child_count; ++k)
      if (may_walk(l, x, k)) total += l.probability[k];
    if (!(total > 0)) return false;
    // Inverse transform sampling over the walkable children, in their fixed order.
    const double u = static_cast<double>(random_.next() >> 11) * 0x1p-53 * total;
    double cumulative = 0;
    Index chosen = no_index;
    for (std::uint8_t k = 0; k < l.child_count; ++k) {
      if (!may_walk(l, x, k)) continue;
      chosen = l.children[k];  // the last walkable child absorbs rounding at the top end
      cumulative += l.probability[k];
      if (u < cumulative) break;
    }
    if (!spaced(chosen, r)) return false;
    occupant_[x] = no_robot;
    occupant_[chosen] = r;
    robot.at = chosen;
    report(SimulationAction::Kind::move, r, x, chosen, robot.carrying);
    return true;
  }

  void report(SimulationAction::Kind kind, std::uint32_t r, Index from, Index to,
              bool carrying) const {
    if (options_.on_action) options_.on_action({kind, result_.steps, r, from, to, carrying});
  }

  // Whether some robot has an action for some outcome of the random choices. If not, and the
  // last step changed nothing, nothing will ever change: a deadlock.
  bool some_robot_can_act() const {
    for (std::uint32_t r = 0; r < robots_.size(); ++r) {
      const Robot& robot = robots_[r];
      if (robot.at == no_index) {
        if (spaced(s_.start(), r)) return true;
        continue;
      }
      if ((robot.carrying && may_take_brick(robot.at)) || s_.is_exit(robot.at)) return true;
      const Links& l = links_[robot.at];
      for (std::uint8_t k = 0; k < l.child_count; ++k)
        if (may_walk(l, robot.at, k) && spaced(l.children[k], r)) return true;
    }
    return false;
  }

  // Empty if some location that may take a brick can be reached, along edges robots may walk
  // now, from the start or from a robot that carries a brick; otherwise why not. Heights only
  // change by attaching, so if this fails once it fails forever.
  std::string why_no_brick_can_be_attached() const {
    std::vector<Index> sources{s_.start()};
    for (const Robot& robot : robots_)
      if (robot.at != no_index && robot.carrying) sources.push_back(robot.at);
    const auto walkable_now = [this](Index from, Direction, Index to) {
      const Links& l = links_[from];
      for (std::uint8_t k = 0; k < l.child_count; ++k)
        if (l.children[k] == to) return may_walk(l, from, k);
      return false;
    };
    const std::vector<std::uint8_t> reached =
        reachable_from(LocationGraph(s_, AnyLocation{}, walkable_now), sources);
    for (Index x = 0; x < s_.cell_count(); ++x)
      if (reached[x] && may_take_brick(x)) return {};
    Index example = no_index;
    for (Index i = 0; i < s_.cell_count() && example == no_index; ++i)
      if (s_.is_location(i) && heights_[i] < s_.height(i)) example = i;
    return fmt::format(
        "{} bricks are missing, e.g. at {} (height {} of {}), but no location a "
        "robot with a brick can reach may take one",
        bricks_left_, format_cell(s_, example), heights_[example], s_.height(example));
  }

  std::string describe_robots() const {
    std::string out;
    for (std::uint32_t r = 0; r < robots_.size(); ++r) {
      const Robot& robot = robots_[r];
      if (robot.at == no_index) {
        out += fmt::format("  robot {} is outside, waiting to enter at {}\n", r + 1,
                           format_cell(s_, s_.start()));
        continue;
      }
      out += fmt::format("  robot {} at {} (height {}){}", r + 1, format_cell(s_, robot.at),
                         heights_[robot.at], robot.carrying ? " carries a brick" : "");
      const Links& l = links_[robot.at];
      std::string ways, blocked;
      for (std::uint8_t k = 0; k < l.child_count; ++k) {
        const Index child = l.children[k];
        const bool walkable = may_walk(l, robot.at, k);
        std::string& list = walkable ? ways : blocked;
        const std::string why = !walkable           ? why_not_walkable(l, robot.at, k)
                                : !spaced(child, r) ? " (too close to a robot)"
                                                    : "";
        list += fmt::format("{}{}{}", list.empty() ? "" : ", ", format_cell(s_, child), why);
      }
      if (!ways.empty())
        out += fmt::format("; may go to {}", ways);
      else if (l.child_count == 0)
        out += "; it has no map child at all (the map is not valid there)";
      else
        out += "; may go nowhere";
      if (!blocked.empty()) out += fmt::format("; not to {}", blocked);
      out += '\n';
    }
    return out;
  }

  // Why a robot at `from` may not walk to its k-th child, as " (reason)".
  std::string why_not_walkable(const Links& l, Index from, std::uint8_t k) const {
    const Index to = l.children[k];
    if (!l.child_traversable[k])
      return fmt::format(" (too steep when finished: target heights {} and {})", s_.height(from),
                         s_.height(to));
    if (l.probability[k] <= 0) return " (its transition probability is 0)";
    return fmt::format(" (now {} bricks against {} here)", heights_[to], heights_[from]);
  }

  SimulationResult finish(SimulationOutcome outcome) {
    result_.outcome = outcome;
    result_.heights = heights_;
    for (std::uint32_t r = 0; r < robots_.size(); ++r) result_.robot_locations[r] = robots_[r].at;
    return std::move(result_);
  }

  // First, so that the time limit also covers setting up the links below.
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  const Structure& s_;
  const SimulationOptions& options_;
  Random random_;
  std::vector<Links> links_;
  std::vector<std::uint32_t> rank_;  // see topological_rank
  Map planned_map_;                  // what `replan` sees and changes
  std::vector<Height> heights_;
  std::vector<std::uint32_t> occupant_;
  std::vector<Robot> robots_;
  std::uint64_t bricks_left_ = 0;
  std::uint64_t last_attachment_step_ = 0;
  SimulationResult result_;
};

}  // namespace

SimulationResult simulate_construction(const Structure& structure, const Map& map,
                                       const SimulationOptions& options) {
  require_structure_and_map(structure, map);
  if (options.robots == 0) throw std::invalid_argument("the simulation needs at least one robot");
  return Construction(structure, map, options).run();
}

}  // namespace termes
