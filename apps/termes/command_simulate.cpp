// `termes simulate STRUCTURE MAP.json [--robots N] [--runs K] [--seed S] [--replay FILE.html
// [--compare MAP2.json]]`: builds the structure with simulated robots (Sec. 8) and prints per
// run the steps to completion, then their mean/min/max (docs/guide.md); --replay writes an
// animated replay of the first run, beside the same run along MAP2 with --compare
// (docs/visual.md). Exit 0 every run completed; 1 some run deadlocked or reached the step
// limit; 2 bad input.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "command.hpp"
#include "front_end.hpp"
#include "input_deadline.hpp"
#include "structure_and_map_input.hpp"
#include "termes/construction/probability_check.hpp"
#include "termes/construction/replay.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/model/validator.hpp"

namespace termes::cli {

namespace {

struct SimulateCommand {
  std::string structure_path;
  std::string map_path;
  std::uint32_t robots = 5;
  std::uint32_t runs = 1;
  std::uint64_t seed = 1;
  std::uint64_t max_steps = SimulationOptions{}.max_steps;
  double time_limit = 0;
  bool uniform = false;
  bool warn_probabilities = false;
  std::string spacing = to_string(SpacingRule::yield_to_robots_ahead);
  bool quiet = false;
  std::string replay_path;
  std::string compare_map_path;
};

// Refuses (exit 2) probabilities robots cannot follow, or warns with --warn-probabilities; says
// when there are none and the uniform ones of Sec. 8's baseline are used instead.
void check_map_probabilities(const SimulateCommand& options, const std::string& map_path,
                             const Structure& structure, const Map& map) {
  if (options.uniform) return;
  if (!map.has_probabilities()) {
    if (!options.quiet)
      std::cerr << fmt::format(
          "note: {} has no transition probabilities, so every traversable child is equally "
          "likely; `termes optimize` computes probabilities that build faster\n",
          map_path);
    return;
  }
  ProbabilityCheckOptions check;
  check.max_listed = 5;
  const ProbabilityReport report = check_probabilities(structure, map, check);
  if (report.ok()) return;
  if (options.warn_probabilities) {
    if (options.quiet) return;
    for (const std::string& line : report.lines())
      std::cerr << fmt::format("warning: {}: {}\n", map_path, line);
    std::cerr << fmt::format("warning: {}: {}; simulating anyway\n", map_path, report.summary());
    return;
  }
  throw InputError(map_path, 0, 0,
                   fmt::format("{}; {} (`termes validate` lists them all). --uniform ignores the "
                               "map's probabilities, `termes optimize` computes valid ones, "
                               "--warn-probabilities simulates anyway",
                               report.lines(1).front(), report.summary()));
}

// Warns if the map is not valid (robots may deadlock) and checks its probabilities.
void check_simulated_map(const SimulateCommand& options, const std::string& map_path,
                         const Structure& structure, const Map& map) {
  if (const ValidationReport report = validate_map(structure, map);
      !report.valid() && !options.quiet)
    std::cerr << fmt::format("warning: {}: {}; the construction may deadlock\n", map_path,
                             report.summary());
  check_map_probabilities(options, map_path, structure, map);
}

// The title of a run's panel in the replay: the map's file name and the probabilities used.
std::string replay_label(const SimulateCommand& options, const std::string& map_path,
                         const Map& map) {
  const std::string name = std::filesystem::path(map_path).filename().string();
  if (options.uniform) return name + ": uniform probabilities (--uniform)";
  return name + (map.has_probabilities() ? ": the map's probabilities"
                                         : ": uniform probabilities (the map has none)");
}

// The --compare run: the first run's seed and options along the other map, recorded for the
// replay; its result on standard error, as the CSV row of a run would give it.
ReplayRun simulate_comparison(const SimulateCommand& options, const Structure& structure,
                              const Map& map, SimulationOptions simulation,
                              std::chrono::steady_clock::time_point started) {
  simulation.seed = options.seed;
  simulation.progress = nullptr;
  if (options.time_limit > 0)
    simulation.time_limit_seconds = std::max(
        1e-9,
        options.time_limit -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  ReplayRecorder recorder(structure);
  simulation.on_action = recorder.callback();
  const SimulationResult result = simulate_construction(structure, map, simulation);
  std::cerr << fmt::format("compare: {}: seed {}, {}, {} steps, {} trips, {} wasted trips\n",
                           options.compare_map_path, simulation.seed, to_string(result.outcome),
                           result.steps, result.trips, result.wasted_trips);
  if (!options.quiet && !result.deadlock_report.empty())
    std::cerr << fmt::format("compare: {}", result.deadlock_report);
  return {replay_label(options, options.compare_map_path, map), result,
          recorder.events(result.steps)};
}

}  // namespace

ExitStatus run_simulate(const SimulateCommand& command) {
  const auto started = std::chrono::steady_clock::now();
  InputDeadline input_deadline(started, command.time_limit, "reading and checking the input",
                               command.quiet);
  const StructureAndMap input = read_structure_and_map(command.structure_path, command.map_path);
  const Structure& structure = input.structure;
  const MapFile& map_file = input.map_file;
  check_output_path(command.replay_path);
  check_simulated_map(command, command.map_path, structure, map_file.map);
  std::optional<MapFile> compared;
  if (!command.compare_map_path.empty()) {
    compared = read_map_file(command.compare_map_path);
    require_same_structure(*compared, structure, command.compare_map_path);
    check_simulated_map(command, command.compare_map_path, structure, compared->map);
  }
  input_deadline.disarm();  // the simulation looks at the rest of the limit itself

  SimulationOptions simulation;
  simulation.robots = command.robots;
  simulation.max_steps = command.max_steps;
  simulation.use_map_probabilities = !command.uniform;
  simulation.spacing = command.spacing == to_string(SpacingRule::strict)
                           ? SpacingRule::strict
                           : SpacingRule::yield_to_robots_ahead;
  auto progress = front_end::ProgressLine::on_terminal(command.quiet);
  std::uint32_t run = 0;
  auto last_report = std::chrono::steady_clock::now();
  if (progress.enabled())
    simulation.progress = [&](const SimulationProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_report < std::chrono::milliseconds(200)) return;
      last_report = now;
      progress.show("run {} of {}: step {}, {} of {} bricks", run, command.runs, p.steps,
                    p.bricks_attached, p.bricks_total);
    };

  std::cout << "run,seed,outcome,steps,trips,wasted_trips\n";
  std::vector<std::uint64_t> completed_steps;
  std::vector<ReplayRun> replay_runs;
  bool timed_out = false;
  for (run = 1; run <= command.runs; ++run) {
    simulation.seed = command.seed + run - 1;
    if (command.time_limit > 0) {
      const double used =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (used >= command.time_limit) {
        timed_out = true;
        break;
      }
      simulation.time_limit_seconds = command.time_limit - used;
    }
    ReplayRecorder recorder(structure);
    const bool recorded = run == 1 && !command.replay_path.empty();
    simulation.on_action = recorded ? recorder.callback() : nullptr;
    const SimulationResult result = simulate_construction(structure, map_file.map, simulation);
    if (recorded)
      replay_runs.push_back({replay_label(command, command.map_path, map_file.map), result,
                             recorder.events(result.steps)});
    progress.clear();
    std::cout << fmt::format("{},{},{},{},{},{}\n", run, simulation.seed, to_string(result.outcome),
                             result.steps, result.trips, result.wasted_trips)
              << std::flush;
    timed_out |= result.outcome == SimulationOutcome::time_limit;
    if (result.outcome == SimulationOutcome::completed)
      completed_steps.push_back(result.steps);
    else if (!command.quiet && !result.deadlock_report.empty())
      std::cerr << fmt::format("run {}: {}", run, result.deadlock_report);
  }
  bool comparison_incomplete = false;
  if (compared && !replay_runs.empty()) {
    ReplayRun comparison =
        simulate_comparison(command, structure, compared->map, simulation, started);
    comparison_incomplete = comparison.result.outcome != SimulationOutcome::completed;
    timed_out |= comparison.result.outcome == SimulationOutcome::time_limit;
    replay_runs.push_back(std::move(comparison));
  }
  if (!replay_runs.empty()) {
    const std::string page =
        replay_html(structure, replay_runs,
                    fmt::format("{}: {} robots, seed {}",
                                std::filesystem::path(command.structure_path).filename().string(),
                                command.robots, command.seed));
    write_output(command.replay_path, page);
    if (!command.quiet)
      std::cerr << fmt::format("replay: {} ({:.0f} KB, {} run{}, {} steps)\n", command.replay_path,
                               page.size() / 1024.0, replay_runs.size(),
                               replay_runs.size() > 1 ? "s" : "", replay_runs.front().result.steps);
  }
  // The summary goes to standard error, so that standard output stays one CSV.
  if (completed_steps.empty()) {
    std::cerr << fmt::format("steps: no run of {} completed\n", command.runs);
    // No run built the structure (deadlock or step limit): a negative answer.
    return timed_out ? ExitStatus::undecided : ExitStatus::negative_answer;
  }
  double sum = 0;
  for (const std::uint64_t s : completed_steps) sum += static_cast<double>(s);
  std::cerr << fmt::format(
      "steps: mean {:.1f} min {} max {} ({} of {} runs completed, {} robots)\n",
      sum / static_cast<double>(completed_steps.size()),
      *std::min_element(completed_steps.begin(), completed_steps.end()),
      *std::max_element(completed_steps.begin(), completed_steps.end()), completed_steps.size(),
      command.runs, command.robots);
  if (completed_steps.size() == command.runs && !comparison_incomplete) return ExitStatus::ok;
  // Not every run built the structure: a negative answer.
  return timed_out ? ExitStatus::undecided : ExitStatus::negative_answer;
}

Command add_simulate_command(CLI::App& parent) {
  auto options = std::make_shared<SimulateCommand>();
  CLI::App* app = parent.add_subcommand(
      "simulate", "Simulate robots building the structure along the map (Sec. 8)");
  app->footer(
      "Run k (from 1) uses seed S + k - 1. Standard output: one CSV row per run "
      "(run,seed,outcome,steps,trips,wasted_trips); standard error: a summary of the steps of "
      "the completed runs. The map's transition probabilities must be ones robots can follow "
      "(see termes validate); a map without them is walked with uniform ones. --replay writes "
      "the first run as an animated web page (docs/visual.md), --compare MAP2.json the same run "
      "along MAP2 beside it.\nExit status: 0 every run completed; 1 some run (or the --compare "
      "run) deadlocked or reached --max-steps; 11 --time-limit reached first; 2 bad input.");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  app->add_option("MAP", options->map_path,
                  "map file (termes-map/1 JSON); its probabilities are used if it has them")
      ->required();
  app->add_option("--robots", options->robots, "number of robots")
      ->check(front_end::whole_number(1, 1'000'000))
      ->capture_default_str();
  app->add_option("--runs", options->runs, "number of runs")
      ->check(front_end::whole_number(1, 1'000'000))
      ->capture_default_str();
  app->add_option("--seed", options->seed, "seed of the first run")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--max-steps", options->max_steps,
                  "give a run up after this many steps; 0: never")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--time-limit", options->time_limit,
                  "seconds for the whole command, reading the input included; a run cut short "
                  "ends as time-limit and the runs after it are not started; 0 means no limit")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_flag("--uniform", options->uniform,
                "ignore the map's probabilities: every traversable child equally likely");
  app->add_flag("--warn-probabilities", options->warn_probabilities,
                "simulate even if the map's probabilities have problems (missing, 0, not "
                "summing to 1, on steep edges), with a warning");
  app->add_option("--spacing", options->spacing,
                  "yield-to-robots-ahead (keep away from robots ahead) or strict (from all "
                  "robots; can deadlock)")
      ->check(CLI::IsMember(
          {to_string(SpacingRule::yield_to_robots_ahead), to_string(SpacingRule::strict)}))
      ->capture_default_str();
  app->add_flag("--quiet", options->quiet, "no progress display and no deadlock reports");
  CLI::Option* replay =
      app->add_option("--replay", options->replay_path,
                      "write an animated replay of the first run to this HTML file: one "
                      "self-contained page, the structure growing brick by brick and the robots "
                      "moving (docs/visual.md)")
          ->type_name("FILE.html");
  app->add_option("--compare", options->compare_map_path,
                  "with --replay: also build along this map of the same structure (same seed and "
                  "options; e.g. MAP without and MAP2 with optimised probabilities) and show both "
                  "side by side; its result goes to standard error")
      ->type_name("MAP2.json")
      ->needs(replay);
  return {app, [options] { return run_simulate(*options); }};
}

}  // namespace termes::cli
