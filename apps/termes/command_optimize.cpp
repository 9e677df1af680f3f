// `termes optimize STRUCTURE MAP.json [--output FILE]`: the map with transition probabilities
// optimised as in Sec. 8 (docs/guide.md). Exit 0 written; 2 bad input (including a map
// that is not valid).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "input_deadline.hpp"
#include "structure_and_map_input.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/probability_heatmap.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/validator.hpp"

namespace termes::cli {

namespace {

struct OptimizeCommand {
  std::string structure_path;
  std::string map_path;
  std::string output;
  std::string method = "auto";
  double min_probability = 0.01;
  bool height_aware = false;
  std::uint64_t max_iterations = 0;  // 0: the method's default
  double time_limit = 0;
  std::string heatmap_before;
  std::string heatmap_after;
  bool quiet = false;
};

double smallest(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
}

}  // namespace

ExitStatus run_optimize(const OptimizeCommand& command) {
  const auto started = std::chrono::steady_clock::now();
  const auto seconds_since = [](std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  };
  for (const std::string* path : {&command.output, &command.heatmap_before, &command.heatmap_after})
    check_output_path(*path);
  InputDeadline input_deadline(started, command.time_limit, "reading and checking the input",
                               command.quiet);
  const StructureAndMap input = read_structure_and_map(command.structure_path, command.map_path);
  // Writing the map with its probabilities takes about as long as reading it did
  // (2.8 s against 3.3 s at 4 x 10^6 locations): the time kept back for the output.
  const double reading_seconds = seconds_since(started);
  const Structure& structure = input.structure;
  const MapFile& map_file = input.map_file;
  if (const ValidationReport report = validate_map(structure, map_file.map); !report.valid())
    throw InputError(command.map_path, 0, 0,
                     fmt::format("not a valid map ({}); `termes validate` lists why: {}",
                                 report.summary(), report.lines(1).front()));

  const TransitionGraph graph(structure, map_file.map);
  const VisitingObjective objective(
      graph, command.height_aware ? remaining_brick_demand(graph, structure) : unit_demand(graph));
  OptimizationOptions optimization;
  optimization.min_probability = command.min_probability;
  input_deadline.disarm();  // the optimiser looks at the rest of the limit itself
  if (command.time_limit > 0) {
    const int heatmaps = !command.heatmap_before.empty() + !command.heatmap_after.empty();
    const double writing_seconds = reading_seconds * (1 + heatmaps);
    const double left = command.time_limit - seconds_since(started) - writing_seconds;
    if (left <= 0) {
      if (!command.quiet)
        std::cerr << fmt::format(
            "optimize: the time limit of {} s leaves no time to optimise: reading and "
            "checking the input took {:.2f} s, and writing the result would take "
            "about {:.2f} s; nothing written\n",
            command.time_limit, seconds_since(started), writing_seconds);
      return ExitStatus::undecided;
    }
    optimization.time_limit_seconds = left;
  }
  if (command.max_iterations > 0) optimization.max_iterations = command.max_iterations;
  optimization.method =
      command.method == "slsqp" ||
              (command.method == "auto" && free_variable_count(graph) <= slsqp_variable_limit)
          ? OptimizationMethod::slsqp
          : OptimizationMethod::projected_gradient;
  auto progress = front_end::ProgressLine::on_terminal(command.quiet);
  if (progress.enabled())
    optimization.progress = [&](const OptimizationProgress& p) {
      progress.show("optimize ({}): iteration {}, objective {:.4e}  {:.1f} s",
                    to_string(optimization.method), p.iterations, p.objective, p.seconds);
    };
  const TransitionProbabilities uniform = uniform_transition_probabilities(graph);
  const OptimizationResult result =
      optimize_transition_probabilities(objective, uniform, optimization);
  progress.clear();

  Map optimised = map_file.map;
  optimised.clear_probabilities();
  store_transition_probabilities(graph, result.transition, optimised);
  const auto before = visiting_probabilities(graph, uniform);
  const auto after = visiting_probabilities(graph, result.transition);
  const nlohmann::json extra = {
      {"optimizer",
       {{"method", to_string(optimization.method)},
        {"objective", command.height_aware ? "equalise-visits-per-brick" : "equalise-visits"},
        {"min_probability", command.min_probability},
        {"uniform_objective", result.initial_objective},
        {"objective_value", result.objective},
        {"iterations", result.iterations},
        {"evaluations", result.evaluations},
        {"seconds", result.seconds},
        {"stop", result.stop_reason}}}};
  write_output(command.output, format_map_json(structure, optimised, extra));

  // Both pictures share one colour scale so that they can be compared.
  HeatmapOptions heatmap;
  heatmap.lowest = std::min({smallest(before), smallest(after), 0.1});
  if (heatmap.lowest <= 0) heatmap.lowest = 1e-6;
  if (!command.heatmap_before.empty()) {
    heatmap.title =
        fmt::format("P_i, uniform probabilities (objective {:.3g})", result.initial_objective);
    write_output(
        command.heatmap_before,
        render_heatmap_svg(structure, visiting_probabilities_by_cell(graph, before), heatmap));
  }
  if (!command.heatmap_after.empty()) {
    heatmap.title = fmt::format("P_i, optimised by {} (objective {:.3g})",
                                to_string(optimization.method), result.objective);
    write_output(
        command.heatmap_after,
        render_heatmap_svg(structure, visiting_probabilities_by_cell(graph, after), heatmap));
  }
  if (!command.quiet)
    std::cerr << fmt::format(
        "optimize ({}): objective {:.4g} -> {:.4g}, smallest P_i {:.3g} -> {:.3g}; "
        "{} iterations, {} evaluations in {:.3f} s ({})\n",
        to_string(optimization.method), result.initial_objective, result.objective,
        smallest(before), smallest(after), result.iterations, result.evaluations, result.seconds,
        result.stop_reason);
  return ExitStatus::ok;
}

Command add_optimize_command(CLI::App& parent) {
  auto options = std::make_shared<OptimizeCommand>();
  CLI::App* app = parent.add_subcommand(
      "optimize",
      "Choose transition probabilities that equalise how often robots visit the "
      "locations at the same distance to the exits (Sec. 8)");
  app->footer(fmt::format(
      "Methods: slsqp (NLopt SLSQP, dense: a few hundred free variables), gradient (projected "
      "gradient, scales to 10^5 edges and more), auto (slsqp up to {} free variables).\n"
      "--time-limit covers the whole command: reading, optimising and writing (the time to "
      "write is estimated by the time it took to read the map).\n"
      "Exit status: 0 map written (at the time limit: the best probabilities found); 11 the "
      "time limit left no time to optimise (nothing written); 2 bad input or a map that is not "
      "valid.",
      slsqp_variable_limit));
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  app->add_option("MAP", options->map_path, "map file (termes-map/1 JSON)")->required();
  app->add_option("--output", options->output, "write the map here instead of standard output");
  app->add_option("--method", options->method, "auto, slsqp or gradient")
      ->check(CLI::IsMember({"auto", "slsqp", "gradient"}))
      ->capture_default_str();
  app->add_option("--min-probability", options->min_probability,
                  "smallest transition probability of any traversable edge (P_min > 0)")
      ->capture_default_str();
  app->add_flag("--height-aware", options->height_aware,
                "equalise visits per brick needed instead of visits");
  app->add_option("--max-iterations", options->max_iterations,
                  "objective evaluations (slsqp) or gradient steps; 0: the default")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--time-limit", options->time_limit,
                  "seconds for the whole command; 0 means no limit")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_option("--heatmap-before", options->heatmap_before,
                  "write an SVG heatmap of the visiting probabilities with uniform probabilities");
  app->add_option("--heatmap-after", options->heatmap_after,
                  "write an SVG heatmap of the visiting probabilities after optimisation");
  app->add_flag("--quiet", options->quiet, "no summary line and no progress display");
  return {app, [options] { return run_optimize(*options); }};
}

}  // namespace termes::cli
