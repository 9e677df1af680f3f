#include "termes/construction/replay.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "termes/io/render_iso.hpp"

namespace termes {

// The page's HTML, script and style: termes/src/construction/replay_page.html, made a string by CMake.
extern const char* const replay_page_template;

namespace {

char move_letter(Index from, Index to, std::uint32_t cols) {
  if (to == from + 1) return 'e';
  if (to + 1 == from) return 'w';
  if (to == from + cols) return 's';
  if (to + cols == from) return 'n';
  throw std::invalid_argument("a simulated robot moved to a location that is not a neighbour");
}

char letter_of(const SimulationAction& action, std::uint32_t cols) {
  switch (action.kind) {
    case SimulationAction::Kind::enter:
      return 'i';
    case SimulationAction::Kind::attach:
      return 'a';
    case SimulationAction::Kind::leave:
      return 'l';
    case SimulationAction::Kind::move:
      return move_letter(action.from, action.to, cols);
  }
  return '?';
}

}  // namespace

void ReplayRecorder::record(const SimulationAction& action) {
  if (action.step != step_) {
    write_step(events_, ended_steps_);
    step_tokens_.clear();
    step_ = action.step;
  }
  step_tokens_.push_back({action.robot, letter_of(action, cols_)});
}

void ReplayRecorder::write_step(std::string& out, std::uint64_t& ended_steps) const {
  if (step_tokens_.empty()) return;
  // The steps before, empty ones included, end first.
  out.append(step_ - 1 - ended_steps, ',');
  std::vector<Token> tokens = step_tokens_;
  std::sort(tokens.begin(), tokens.end(),
            [](const Token& a, const Token& b) { return a.robot < b.robot; });
  std::uint32_t implied_robot = 0;
  for (const Token& token : tokens) {
    out += token.letter;
    if (token.robot != implied_robot) out += std::to_string(token.robot);
    implied_robot = token.robot + 1;
  }
  out += ',';
  ended_steps = step_;
}

std::string ReplayRecorder::events(std::uint64_t steps) const {
  std::string out = events_;
  std::uint64_t ended_steps = ended_steps_;
  write_step(out, ended_steps);
  if (steps > ended_steps) out.append(steps - ended_steps, ',');
  return out;
}

std::uint32_t height_checksum(std::span<const Height> heights) {
  std::uint32_t h = 0;
  for (const Height height : heights) h = h * 31u + static_cast<std::uint32_t>(height);
  return h;
}

std::string replay_html(const Structure& s, std::span<const ReplayRun> runs,
                        const std::string& title) {
  const IsoLayout layout = iso_layout(s);
  Height highest = 1;
  for (const Height h : s.heights()) highest = std::max(highest, h);
  // The colour of every level; for very tall structures of 1024 evenly spaced ones (the page
  // picks palette[floor((level - 1) * size / highest)]).
  const Height palette_size = std::min<Height>(highest, 1024);
  nlohmann::json palette = nlohmann::json::array();
  for (Height k = 0; k < palette_size; ++k)
    palette.push_back(iso_level_colour(
        static_cast<Height>(1 + std::uint64_t{k} * highest / palette_size), highest));
  nlohmann::json data = {{"title", title},
                         {"rows", s.rows()},
                         {"cols", s.cols()},
                         {"heights", std::vector<Height>(s.heights().begin(), s.heights().end())},
                         {"start", s.start()},
                         {"exits", s.exits()},
                         {"layout",
                          {{"surface", layout.surface},
                           {"tile_width", layout.tile_width},
                           {"brick_height", layout.brick_height}}},
                         {"palette", palette},
                         {"runs", nlohmann::json::array()}};
  for (const ReplayRun& run : runs)
    data["runs"].push_back({{"label", run.label},
                            {"robots", run.result.robot_locations.size()},
                            {"outcome", to_string(run.result.outcome)},
                            {"steps", run.result.steps},
                            {"trips", run.result.trips},
                            {"wasted_trips", run.result.wasted_trips},
                            {"events", run.events}});
  std::string json = data.dump();
  // Inside <script> the text "</script>" would end the element early; '<' only occurs within
  // JSON strings, where \u003c means the same.
  std::string safe;
  safe.reserve(json.size());
  for (const char ch : json) safe += ch == '<' ? std::string("\\u003c") : std::string(1, ch);

  std::string page = replay_page_template;
  const std::string data_marker = "/*REPLAY_DATA*/", title_marker = "<!--REPLAY_TITLE-->";
  page.replace(page.find(data_marker), data_marker.size(), safe);
  page.replace(page.find(title_marker), title_marker.size(), xml_escape(title));
  return page;
}

}  // namespace termes
