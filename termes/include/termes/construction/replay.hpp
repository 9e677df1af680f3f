// The animated replay of `termes simulate --replay`: one self-contained HTML page (inline script
// and style, nothing fetched from anywhere) that shows the structure rising brick by brick in the
// isometric view of termes/io/render_iso.hpp as the simulated robots build it, with play/pause, a
// step slider, the speed, and counters of steps, bricks, trips and wasted trips. Several runs
// (e.g. the same structure with uniform and with optimised probabilities) are shown side by side
// and played together. docs/visual.md describes the page.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "termes/construction/simulation.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// Records the actions of one run compactly, per step only the robots that acted, in the order
// of their numbers (within a step the order does not matter: every robot acts once and only on
// itself and its own location): one token per action, a letter and then the robot's number
// (from 0), left out when it is one more than the robot before in the step (0 for the first),
// and a ',' after every step. Letters: i enters, a attaches its brick, l leaves, n e s w moves
// one location north, east, south or west. "i,ei,,sa12,l3," is: step 1 robot 0 enters; step 2
// robot 0 moves east and robot 1 enters; nothing in step 3; step 4 robot 0 moves south and robot
// 12 attaches its brick; step 5 robot 3 leaves. With 5 robots a step costs about 6 bytes
// (docs/visual.md).
class ReplayRecorder {
 public:
  explicit ReplayRecorder(const Structure& structure) : cols_(structure.cols()) {}

  // For SimulationOptions::on_action; the recorder must outlive the run.
  std::function<void(const SimulationAction&)> callback() {
    return [this](const SimulationAction& action) { record(action); };
  }
  void record(const SimulationAction& action);
  // The tokens of steps 1 to `steps` (a run's SimulationResult::steps).
  std::string events(std::uint64_t steps) const;

 private:
  struct Token {
    std::uint32_t robot;
    char letter;
  };
  // Appends the tokens of step `step` to `out`, with the commas of the steps before it.
  void write_step(std::string& out, std::uint64_t& ended_steps) const;

  std::uint32_t cols_;
  std::string events_;             // the steps that are complete
  std::uint64_t ended_steps_ = 0;  // steps whose ',' is in events_
  std::uint64_t step_ = 0;         // the step that `step_tokens_` belong to
  std::vector<Token> step_tokens_;
};

struct ReplayRun {
  std::string label;  // what the panel is titled, e.g. the map and its probabilities
  SimulationResult result;
  std::string events;  // ReplayRecorder::events(result.steps)
};

// The page. Its URL fragment chooses the first frame: none plays from step 0, #step=N shows step
// N and #end the last step, both paused. Every panel (<section class="run">) keeps in its data-
// attributes what it shows: data-step, data-bricks, data-trips, data-wasted-trips and
// data-checksum, the height_checksum of the heights it draws, so that a browser test can tell
// that the last frame shows the finished structure.
std::string replay_html(const Structure& structure, std::span<const ReplayRun> runs,
                        const std::string& title);

// A checksum of heights in row-major order: h = h * 31 + height (mod 2^32), from h = 0.
std::uint32_t height_checksum(std::span<const Height> heights);

}  // namespace termes
