// `termes validate STRUCTURE MAP.json`: exit 0 valid; 1 invalid (a property or the
// probabilities), one problem per line; 2 bad input.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "termes/construction/probability_check.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

namespace termes::cli {

namespace {
struct ValidateCommand {
  std::string structure_path;
  std::string map_path;
  std::size_t max_lines = 100;
  bool quiet = false;
  bool warn_probabilities = false;
  StructureInputOptions input;
};
}  // namespace

ExitStatus run_validate(const ValidateCommand& command) {
  const Structure structure = read_structure(command.structure_path, command.input, command.quiet);
  const MapFile map_file = read_map_file(command.map_path);
  require_same_structure(map_file, structure, command.map_path);
  ValidationOptions validation;
  validation.max_listed_per_property = command.max_lines;
  const ValidationReport report = validate_map(structure, map_file.map, validation);
  ProbabilityCheckOptions probability_options;
  probability_options.max_listed = command.max_lines;
  const ProbabilityReport probabilities =
      check_probabilities(structure, map_file.map, probability_options);
  const bool warn_only = command.warn_probabilities;
  if (warn_only && !probabilities.ok() && !command.quiet) {
    for (const std::string& line : probabilities.lines()) std::cerr << "warning: " << line << '\n';
    std::cerr << "warning: " << probabilities.summary() << '\n';
  }
  if (report.valid() && (probabilities.ok() || warn_only)) {
    if (!command.quiet)
      std::cout << fmt::format(
          "valid map: {} locations{}\n", structure.location_count(),
          probabilities.has_probabilities && probabilities.ok() ? ", probabilities sum to 1" : "");
    return ExitStatus::ok;
  }
  if (command.quiet) return ExitStatus::negative_answer;
  for (const std::string& line : report.lines()) std::cout << line << '\n';
  if (!warn_only)
    for (const std::string& line : probabilities.lines()) std::cout << line << '\n';
  if (!report.valid()) std::cerr << report.summary() << '\n';
  if (!warn_only && !probabilities.ok()) std::cerr << probabilities.summary() << '\n';
  return ExitStatus::negative_answer;
}

Command add_validate_command(CLI::App& parent) {
  auto options = std::make_shared<ValidateCommand>();
  CLI::App* app = parent.add_subcommand(
      "validate", "Check a map against every property of a valid map (docs/formats.md)");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  app->add_option("MAP", options->map_path, "map file (termes-map/1 JSON)")->required();
  app->add_option("--max-violations", options->max_lines,
                  "list at most this many violations per property (all are counted)")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_flag("--warn-probabilities", options->warn_probabilities,
                "report problems with the map's transition probabilities as warnings on "
                "standard error instead of calling the map invalid");
  app->add_flag("--quiet", options->quiet,
                "no output: only the exit status (0 valid, 1 invalid, 2 bad input)");
  add_structure_input_options(*app, options->input);
  app->footer(
      "A map's transition probabilities, if it has any, are checked too: every "
      "traversable outgoing edge of a location has one above 0, they sum to 1, and "
      "steep edges have none above 0.\nExit status: 0 valid; 1 invalid (one problem "
      "per line on standard output, a summary on standard error); 2 bad input.");
  return {app, [options] { return run_validate(*options); }};
}

}  // namespace termes::cli
