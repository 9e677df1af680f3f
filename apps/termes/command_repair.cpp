// `termes repair STRUCTURE [--max-changes K] [--changes raise|lower|any] [--max-step N]
//                 [--allow-remove] [--allow-add] [--keep LOCATIONS] [--time-limit S]
//                 [--output REPAIRED.txt] [--map MAP.json]`:
// exit 0 repaired (or buildable as it is), 10 no repair within K changes, 11 undecided (a
// repair found by the time limit is written, not proved the fewest), 2 bad input.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bfd/registry.hpp"
#include "command.hpp"
#include "front_end.hpp"
#include "input_deadline.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/repair/repair.hpp"

namespace termes::cli {

namespace {

struct RepairCommand {
  std::string structure_path;
  std::uint64_t max_changes = 0;
  bool bounded = false;  // --max-changes given
  std::string changes = "any";
  unsigned max_step = 2;
  std::vector<std::string> keep;
  bool allow_remove = false;
  bool allow_add = false;
  double time_limit = 0;
  std::string output;
  std::string map_path;
  bool quiet = false;
  bool statistics = false;
  StructureInputOptions input;
};

// The locations of one --keep value: "R,C" or "(R,C)", several separated by blanks or ';'.
std::vector<Index> parse_kept_locations(const std::string& text, const Structure& structure) {
  std::vector<Index> kept;
  std::size_t at = 0;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(
        fmt::format("--keep '{}': {} at character {}; expected locations as ROW,COL or (ROW,COL), "
                    "separated by blanks or ';'",
                    text, what, at + 1));
  };
  const auto skip = [&](auto&& is_separator) {
    while (at < text.size() && is_separator(text[at])) ++at;
  };
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  const auto number = [&](const char* which) {
    skip(blank);
    const std::size_t first = at;
    std::uint64_t value = 0;
    while (at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])) &&
           value <= std::numeric_limits<std::uint32_t>::max())
      value = 10 * value + static_cast<std::uint64_t>(text[at++] - '0');
    if (at == first) fail(fmt::format("expected the {} number", which));
    if (value > std::numeric_limits<std::uint32_t>::max())
      fail(fmt::format("the {} is too large", which));
    skip(blank);
    return value;
  };
  for (;;) {
    skip([&](char c) { return blank(c) || c == ';'; });
    if (at == text.size()) break;
    const bool parenthesis = text[at] == '(';
    if (parenthesis) ++at;
    const std::uint64_t row = number("row");
    if (at == text.size() || text[at] != ',') fail("expected ',' between row and column");
    ++at;
    const std::uint64_t col = number("column");
    if (parenthesis) {
      if (at == text.size() || text[at] != ')') fail("expected ')'");
      ++at;
    }
    if (!structure.in_grid(static_cast<std::int64_t>(row), static_cast<std::int64_t>(col)))
      throw std::invalid_argument(
          fmt::format("--keep: ({},{}) is outside the grid of {} rows and {} columns", row, col,
                      structure.rows(), structure.cols()));
    const Index v =
        structure.index(static_cast<std::uint32_t>(row), static_cast<std::uint32_t>(col));
    if (!structure.is_location(v))
      throw std::invalid_argument(fmt::format(
          "--keep: ({},{}) is not a location (the structure has no brick there)", row, col));
    kept.push_back(v);
  }
  return kept;
}

HeightChangeDirection direction_from_name(const std::string& name) {
  if (name == "raise") return HeightChangeDirection::raise;
  if (name == "lower") return HeightChangeDirection::lower;
  return HeightChangeDirection::any;
}

}  // namespace

ExitStatus run_repair(const RepairCommand& command) {
  const auto started = std::chrono::steady_clock::now();
  check_output_path(command.output);
  check_output_path(command.map_path);
  // The repair stops itself at the limit, except inside steps that do not look at the
  // clock (reading, the faces of a large grid, freeing the solver): past the limit and
  // a grace of 0.1 s the watchdog ends the command with 11, before anything is written.
  InputDeadline deadline(started, command.time_limit > 0 ? command.time_limit + 0.1 : 0,
                         "repairing", command.quiet);
  const Structure structure = read_structure(command.structure_path, command.input, command.quiet);
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw InputError(command.structure_path, 1, 1, problem);
  RepairOptions repair;
  if (command.bounded) repair.max_changes = command.max_changes;
  repair.direction = direction_from_name(command.changes);
  repair.max_step = command.max_step;
  repair.allow_remove = command.allow_remove;
  repair.allow_add = command.allow_add;
  for (const std::string& text : command.keep)
    for (const Index v : parse_kept_locations(text, structure)) repair.keep.push_back(v);
  if (command.time_limit > 0)
    repair.limits.time_limit_seconds = std::max(
        1e-3,
        command.time_limit -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  auto progress = front_end::ProgressLine::on_terminal(command.quiet);
  if (progress.enabled())
    repair.limits.progress = [&](const CompileProgress& p) { show(progress, "repair", p); };
  const RepairResult result =
      repair_structure(structure, repair, *builtin_compilers().find("exact"));
  deadline.disarm();
  progress.clear();

  if (result.status == RepairStatus::repaired) {
    write_output(command.output, format_structure(*result.structure));
    if (!command.map_path.empty())
      write_output(command.map_path, format_map_json(*result.structure, *result.map,
                                                     {{"repaired_from", command.structure_path},
                                                      {"changes", result.changes.size()}}));
  }
  if (!command.quiet) {
    std::string summary;
    if (result.status == RepairStatus::repaired)
      summary = result.changes.empty()
                    ? "repair: buildable as it is, nothing changed"
                    : fmt::format("repair: {} change{} ({})", result.changes.size(),
                                  result.changes.size() == 1 ? "" : "s",
                                  result.proved_fewest
                                      ? "proved the fewest"
                                      : fmt::format("not proved the fewest: at least {} needed",
                                                    result.lower_bound));
    else if (result.status == RepairStatus::none_within_limit)
      summary = "repair: no repair within the limit";
    else
      summary = "repair: undecided";
    // The search and the independent check by exact apart.
    const double check_seconds = result.statistics.extra_value("check_seconds");
    std::cerr << fmt::format(
        "{} ({} locations) in {:.3f} s{}\n", summary, structure.location_count(),
        result.statistics.seconds - check_seconds,
        check_seconds > 0 ? fmt::format("; checked in {:.3f} s", check_seconds) : "");
    for (const HeightChange& change : result.changes)
      std::cerr << describe(structure, change) << '\n';
    if (!result.reason.empty()) std::cerr << result.reason << '\n';
  }
  if (command.statistics)
    for (const auto& [key, value] : result.statistics.extra)
      std::cerr << key << ": " << value << '\n';
  switch (result.status) {
    case RepairStatus::repaired:
      // A repair written at the time limit, not proved the fewest, is undecided.
      return result.proved_fewest || result.changes.empty() ? ExitStatus::ok
                                                            : ExitStatus::undecided;
    case RepairStatus::none_within_limit:
      return ExitStatus::unbuildable;
    case RepairStatus::undecided:
      return ExitStatus::undecided;
  }
  return ExitStatus::internal_error;
}

Command add_repair_command(CLI::App& parent) {
  auto options = std::make_shared<RepairCommand>();
  CLI::App* app = parent.add_subcommand(
      "repair", "Change as few target heights as possible to make a structure buildable");
  app->footer(
      "Writes the repaired structure (standard output unless --output) and lists the changes "
      "on standard error as '(r,c): 3 -> 2'. The start and the exits are never changed. A "
      "changed location takes a candidate height: within --max-step bricks of its target, or "
      "within one brick of a neighbour's target; with --allow-remove a location may go, with "
      "--allow-add a hole beside a location may become one. Every repaired structure is "
      "checked by the exact compiler and the validator.\n"
      "Exit status: 0 repaired (no changes if the structure is buildable as it is); 10 proved "
      "that no repair with at most --max-changes changes exists (or none at all among the "
      "candidate heights); 11 undecided: the time limit was reached, and the best repair found "
      "by then is written, with the proved lower bound, or none; 2 bad input.");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  CLI::Option* max_changes =
      app->add_option(
             "--max-changes", options->max_changes,
             "give up (exit 10, with a proof) when more than K changed locations are needed; "
             "default: no bound")
          ->check(front_end::whole_number(0, 1u << 30));
  app->add_option("--changes", options->changes,
                  "raise (only add bricks), lower (only remove bricks, never below one) or any")
      ->check(CLI::IsMember({"raise", "lower", "any"}))
      ->capture_default_str();
  app->add_option("--max-step", options->max_step,
                  "a change moves a height by at most this many bricks (besides matching a "
                  "neighbour's height within one)")
      ->check(front_end::whole_number(1, 1000))
      ->capture_default_str();
  app->add_flag("--allow-remove", options->allow_remove,
                "a change may also remove a location (height 0); the start and the exits stay");
  app->add_flag("--allow-add", options->allow_add,
                "a change may also make a hole beside a location a location, as high as a "
                "neighbour or one brick off (bridges a moat, joins an island)");
  app->add_option("--keep", options->keep,
                  "locations never to change, as ROW,COL or (ROW,COL), several separated by "
                  "blanks or ';'; may be repeated");
  app->add_option("--time-limit", options->time_limit,
                  "seconds for the whole command, the check by exact included; 0 means no limit")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_option("--output", options->output,
                  "write the repaired structure here instead of standard output");
  app->add_option("--map", options->map_path, "also write a map of the repaired structure here");
  app->add_flag("--quiet", options->quiet, "no summary, no list of changes, no progress display");
  app->add_flag("--statistics", options->statistics,
                "also print the repair's counters on standard error, one 'name: value' per line");
  add_structure_input_options(*app, options->input);
  return {app, [options, max_changes] {
            options->bounded = max_changes->count() > 0;
            return run_repair(*options);
          }};
}

}  // namespace termes::cli
