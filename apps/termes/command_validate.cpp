// `termes validate STRUCTURE MAP.json`: exit 0 valid; 1 invalid, one violation per line; 2 bad input.
#include <iostream>

#include "command.hpp"
#include "termes/map_json.hpp"
#include "termes/structure_format.hpp"
#include "termes/validator.hpp"

namespace termes::cli {

namespace {
struct ValidateOptions {
  std::string structure_path;
  std::string map_path;
  std::size_t max_lines = 100;
  bool quiet = false;
  StructureInputOptions input;
};
}  // namespace

Command add_validate_command(CLI::App& parent) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* app = parent.add_subcommand(
      "validate", "Check a map against every property of a valid map (docs/formats.md)");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  app->add_option("MAP", options->map_path, "map file (termes-map/1 JSON)")->required();
  app->add_option("--max-violations", options->max_lines,
                  "list at most this many violations per property (all are counted)")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_flag("--quiet", options->quiet,
                "no output: only the exit status (0 valid, 1 invalid, 2 bad input)");
  add_structure_input_options(*app, options->input);
  app->footer("Exit status: 0 valid; 1 invalid (one violation per line on standard output); 2 "
              "bad input.");
  return {app, [options] {
            options->input.quiet = options->quiet;
            const Structure structure = read_structure(options->structure_path, options->input);
            const MapFile map_file = read_map_file(options->map_path);
            require_same_structure(map_file, structure, options->map_path);
            ValidationOptions validation;
            validation.max_listed_per_property = options->max_lines;
            const ValidationReport report = validate_map(structure, map_file.map, validation);
            if (report.valid()) {
              if (!options->quiet)
                std::cout << "valid map: " << structure.location_count() << " locations\n";
              return exit_ok;
            }
            if (options->quiet) return exit_invalid_map;
            for (const std::string& line : report.lines()) std::cout << line << '\n';
            std::cerr << report.summary() << '\n';
            return exit_invalid_map;
          }};
}

}  // namespace termes::cli
