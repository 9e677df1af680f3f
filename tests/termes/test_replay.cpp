// The construction replay (termes/construction/replay.hpp): the compact event record and the page.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "support/text_search.hpp"
#include "termes/construction/replay.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"

using namespace termes;
using termes::testing::count_occurrences;

namespace {

// Decodes a ReplayRecorder record as the page does and returns the final heights; also counts
// the steps and trips.
struct Decoded {
  std::vector<Height> heights;
  std::uint64_t steps = 0, trips = 0, wasted_trips = 0;
};
Decoded decode(const Structure& s, std::uint32_t robots, const std::string& events) {
  Decoded out{std::vector<Height>(s.cell_count(), 0)};
  std::vector<Index> at(robots, no_index);
  std::vector<bool> carrying(robots, false);
  std::uint32_t next_robot = 0;  // a token without a number: the robot after the one before
  for (std::size_t k = 0; k < events.size();) {
    const char letter = events[k++];
    if (letter == ',') {
      ++out.steps;
      next_robot = 0;
      continue;
    }
    std::uint32_t r = next_robot;
    if (k < events.size() && events[k] >= '0' && events[k] <= '9') {
      r = 0;
      while (k < events.size() && events[k] >= '0' && events[k] <= '9')
        r = r * 10 + (events[k++] - '0');
    }
    next_robot = r + 1;
    REQUIRE(r < robots);
    switch (letter) {
      case 'i':
        at[r] = s.start();
        carrying[r] = true;
        break;
      case 'a':
        ++out.heights[at[r]];
        carrying[r] = false;
        break;
      case 'l':
        ++out.trips;
        out.wasted_trips += carrying[r];
        at[r] = no_index;
        carrying[r] = false;
        break;
      case 'n':
        at[r] -= s.cols();
        break;
      case 's':
        at[r] += s.cols();
        break;
      case 'e':
        at[r] += 1;
        break;
      case 'w':
        at[r] -= 1;
        break;
      default:
        FAIL("unknown event letter " << letter);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the replay record: one token per action, a comma after every step", "[replay]") {
  const Structure s = parse_structure("1S 1 1\n1 1 1E\n", "record");
  ReplayRecorder recorder(s);
  using Kind = SimulationAction::Kind;
  recorder.record({Kind::enter, 1, 0, 0, 0, false});
  recorder.record({Kind::move, 2, 0, 0, 1, true});
  recorder.record({Kind::enter, 2, 1, 0, 0, false});
  recorder.record({Kind::move, 4, 0, 1, 4, true});  // step 3: nobody acted
  recorder.record({Kind::attach, 4, 12, 0, 0, true});
  recorder.record({Kind::move, 5, 0, 4, 5, true});
  recorder.record({Kind::leave, 6, 0, 5, 5, true});
  recorder.record({Kind::move, 6, 1, 0, 3, true});
  recorder.record({Kind::leave, 7, 3, 5, 5, false});
  recorder.record({Kind::move, 7, 1, 3, 4, true});
  CHECK(recorder.events(7) == "i,ei,,sa12,e,ls,e1l3,");
  CHECK(recorder.events(9) == "i,ei,,sa12,e,ls,e1l3,,,");  // the run went on without actions
  CHECK_THROWS_AS(recorder.record({Kind::move, 8, 0, 0, 5, true}), std::invalid_argument);
}

TEST_CASE("a recorded run decodes to the run's heights, steps and trips", "[replay]") {
  const GeneratedStructure g = generate(Family::random_buildable, {15, 2, 4});
  SimulationOptions options;
  options.robots = 5;
  ReplayRecorder recorder(g.structure);
  options.on_action = recorder.callback();
  const SimulationResult result = simulate_construction(g.structure, *g.witness, options);
  REQUIRE(result.outcome == SimulationOutcome::completed);
  const std::string events = recorder.events(result.steps);
  const Decoded decoded = decode(g.structure, options.robots, events);
  CHECK(decoded.heights == result.heights);
  CHECK(decoded.steps == result.steps);
  CHECK(decoded.trips == result.trips);
  CHECK(decoded.wasted_trips == result.wasted_trips);
  // Compact: with 5 robots a step costs about 6 bytes (docs/visual.md).
  CHECK(static_cast<double>(events.size()) / static_cast<double>(result.steps) < 7);
  CHECK(height_checksum(result.heights) == height_checksum(g.structure.heights()));
}

TEST_CASE("the replay page is self-contained and carries every run", "[replay]") {
  const GeneratedStructure g = generate(Family::random_buildable, {6, 3, 3});
  std::vector<ReplayRun> runs;
  for (const bool map_probabilities : {false, true}) {
    SimulationOptions options;
    options.use_map_probabilities = map_probabilities;
    ReplayRecorder recorder(g.structure);
    options.on_action = recorder.callback();
    const SimulationResult result = simulate_construction(g.structure, *g.witness, options);
    runs.push_back(
        {map_probabilities ? "</script> map" : "uniform", result, recorder.events(result.steps)});
  }
  const std::string page = replay_html(g.structure, runs, "a <title> & more");
  CHECK_THAT(page, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(page, Catch::Contains("<title>a &lt;title&gt; &amp; more</title>"));
  // Nothing is fetched: no external script, style, image or address.
  CHECK(count_occurrences(page, "src=") == 0);
  CHECK(count_occurrences(page, "<link") == 0);
  CHECK(count_occurrences(page, "http") == 0);
  // A label cannot end the data script early.
  CHECK(count_occurrences(page, "</script>") == 2);
  CHECK_THAT(page, Catch::Contains(runs[0].events));
  CHECK_THAT(page, Catch::Contains(runs[1].events));
  CHECK_THAT(page, !Catch::Contains("/*REPLAY_DATA*/"));
}

TEST_CASE("height checksums: h * 31 + height, row-major", "[replay]") {
  const std::vector<Height> heights{1, 2, 0, 3};
  CHECK(height_checksum(heights) == ((1u * 31 + 2) * 31 + 0) * 31 + 3);
  CHECK(height_checksum(std::vector<Height>{}) == 0);
  // Wraps modulo 2^32, as the page's Math.imul does (value computed in Python).
  CHECK(height_checksum(std::vector<Height>(10, 1000000)) == 2098554880u);
}
