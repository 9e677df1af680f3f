// `termes render STRUCTURE [MAP.json] [--compiler NAME | --changes-from ORIGINAL.txt]
//                [--format ascii|svg] [--output FILE]`.
#include <algorithm>
#include <chrono>
#include <iostream>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "command.hpp"
#include "front_end.hpp"
#include "termes/construction_quality.hpp"
#include "termes/input_error.hpp"
#include "termes/map_json.hpp"
#include "termes/render.hpp"
#include "termes/repair.hpp"
#include "termes/structure_format.hpp"
#include "termes/validator.hpp"

namespace termes::cli {

namespace {
struct RenderCommandOptions {
  std::string structure_path;
  std::string map_path;
  std::string compiler;
  std::string changes_from;
  std::string format = "ascii";
  std::string output;
  double time_limit = 0;
  std::uint64_t memory_limit_mb = 0;
  bool quiet = false;
  StructureInputOptions input;
};
}  // namespace

Command add_render_command(CLI::App& parent) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* app = parent.add_subcommand(
      "render", "Draw a structure, and its map if given, as ASCII art or SVG");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for stdin)")
      ->required();
  app->add_option("MAP", options->map_path, "map file (termes-map/1 JSON)");
  app->add_option("--compiler", options->compiler,
                  "run this compiler and draw its map, or the locations where it got stuck "
                  "(marked *) and why (on standard error)")
      ->check(CLI::IsMember(builtin_compilers().names()))
      ->excludes(app->get_option("MAP"));
  app->add_option("--changes-from", options->changes_from,
                  "ORIGINAL.txt: mark (*, and orange in SVG) the locations whose heights differ "
                  "from this structure of the same grid, e.g. the input of `termes repair`, and "
                  "list them in the title")
      ->excludes(app->get_option("--compiler"));
  app->add_option("--format", options->format, "ascii or svg")
      ->check(CLI::IsMember({"ascii", "svg"}))
      ->capture_default_str();
  app->add_option("--output", options->output, "write here instead of standard output");
  app->add_option("--time-limit", options->time_limit,
                  "with --compiler: seconds for the whole command, reading and drawing included; 0 "
                  "means no limit")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_option("--memory-limit", options->memory_limit_mb,
                  "with --compiler: megabytes for the whole process; 0 means no limit")
      ->check(front_end::whole_number(0, 1u << 30))
      ->capture_default_str();
  app->add_flag("--quiet", options->quiet, "no status lines on standard error");
  add_structure_input_options(*app, options->input);
  app->footer(
      "Exit status: 0 drawn (and, with a map, the map is valid; with --compiler, a map was "
      "found); 1 drawn, but the map is not valid; 10 drawn, and the compiler proved the "
      "structure unbuildable; 11 drawn, and the compiler was undecided; 2 bad input.");
  return {app, [options] {
            const auto started = std::chrono::steady_clock::now();
            check_output_path(options->output);
            options->input.quiet = options->quiet;
            if (options->compiler.empty() && (options->time_limit > 0 || options->memory_limit_mb > 0))
              throw std::invalid_argument("--time-limit and --memory-limit apply to --compiler");
            const Structure structure = read_structure(options->structure_path, options->input);
            // Drawing the structure takes about as long as reading it did (0.25 s against 0.3 s
            // at 10^6 locations): the compiler's limit keeps that back.
            const double reading_seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::optional<MapFile> map_file;
            RenderOptions render;
            if (!options->map_path.empty()) {
              map_file = read_map_file(options->map_path);
              require_same_structure(*map_file, structure, options->map_path);
              render.map = &map_file->map;
            }
            if (!options->changes_from.empty()) {
              const Structure original = read_structure(options->changes_from, options->input);
              if (original.rows() != structure.rows() || original.cols() != structure.cols())
                throw InputError(options->changes_from, 1, 1, fmt::format(
                    "has {} x {} cells, but {} has {} x {}: --changes-from needs the same grid",
                    original.rows(), original.cols(), options->structure_path, structure.rows(),
                    structure.cols()));
              const std::vector<HeightChange> changes = height_changes(original, structure);
              constexpr std::size_t listed = 10;
              render.title = fmt::format("{} change{} from {}", changes.size(),
                                         changes.size() == 1 ? "" : "s", options->changes_from);
              for (std::size_t k = 0; k < changes.size(); ++k) {
                render.highlighted.push_back(changes[k].location);
                if (k < listed) render.title += (k ? ", " : ": ") + describe(structure, changes[k]);
              }
              if (changes.size() > listed)
                render.title += fmt::format(" and {} more", changes.size() - listed);
              render.highlight_meaning = "locations changed from " + options->changes_from;
            }
            if (options->format == "svg")
              warn_if_large_svg(structure, render.map || !options->compiler.empty(),
                                options->quiet);
            std::optional<CompileResult> compiled;
            if (!options->compiler.empty()) {
              CompileOptions compile;
              if (options->time_limit > 0)
                compile.time_limit_seconds = std::max(
                    1e-3, options->time_limit - reading_seconds -
                              std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                            started)
                                  .count());
              compile.memory_limit_kb = options->memory_limit_mb * 1024;
              limit_address_space(options->memory_limit_mb);
              compiled = run_compiler(*builtin_compilers().find(options->compiler), structure,
                                      compile);
              if (compiled->map) render.map = &*compiled->map;
              render.highlighted = compiled->highlighted;
              render.highlight_meaning = highlight_meaning(*compiled);
              if (!options->quiet) {
                std::cerr << options->compiler << ": " << to_string(compiled->status) << '\n';
                if (!compiled->reason.empty()) std::cerr << compiled->reason << '\n';
              }
            }
            write_output(options->output, options->format == "svg"
                                              ? render_svg(structure, render)
                                              : render_ascii(structure, render));
            if (render.map) {
              const ValidationReport report = validate_map(structure, *render.map);
              if (!options->quiet) {
                std::cerr << "validation: " << report.summary() << '\n';
                for (const std::string& line : report.lines(5)) std::cerr << "  " << line << '\n';
                if (report.valid())
                  std::cerr << describe(assess_construction(structure, *render.map), structure)
                            << '\n';
              }
              if (!report.valid()) return exit_invalid_map;
            }
            if (compiled && compiled->status == CompileStatus::unbuildable) return exit_unbuildable;
            if (compiled && compiled->status == CompileStatus::undecided) return exit_undecided;
            return exit_ok;
          }};
}

}  // namespace termes::cli
