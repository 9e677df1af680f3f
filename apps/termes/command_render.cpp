// `termes render STRUCTURE [MAP.json] [--compiler NAME | --changes-from ORIGINAL.txt]
//                [--format ascii|svg|iso] [--output FILE]`; an --output ending in .png is
// converted from the SVG by rsvg-convert (docs/visual.md).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "command.hpp"
#include "front_end.hpp"
#include "termes/construction/construction_quality.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/io/render_iso.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/validator.hpp"
#include "termes/repair/repair.hpp"

namespace termes::cli {

namespace {
struct RenderCommand {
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

bool names_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  for (char& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return extension == ".png";
}

// Writes the SVG document `svg` as a PNG file through rsvg-convert (Debian librsvg2-bin), which
// draws SVG faithfully and quickly; the SVG goes through a temporary file. Throws InputError
// (exit 2) if rsvg-convert is missing or fails.
void write_png(const std::string& path, const std::string& svg) {
  char temporary[] = "/tmp/termes-render-XXXXXX.svg";
  const int descriptor = mkstemps(temporary, 4);
  if (descriptor < 0)
    throw InputError(path, 0, 0, "cannot create a temporary SVG file in /tmp to convert to PNG");
  close(descriptor);
  struct RemoveTemporary {
    const char* name;
    ~RemoveTemporary() { std::remove(name); }
  } remove_temporary{temporary};
  std::ofstream(temporary, std::ios::binary) << svg;
  std::string program = "rsvg-convert", format_flag = "--format=png",
              output_flag = "--output=" + path;
  char* arguments[] = {program.data(), format_flag.data(), output_flag.data(), temporary, nullptr};
  pid_t child = 0;
  if (const int error = posix_spawnp(&child, program.c_str(), nullptr, nullptr, arguments, environ);
      error != 0)
    throw InputError(path, 0, 0,
                     fmt::format("writing PNG needs the program rsvg-convert (Debian package "
                                 "librsvg2-bin): {}; or write an .svg file instead",
                                 std::strerror(error)));
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(path, 0, 0,
                     "rsvg-convert could not convert the SVG to PNG (its message is above)");
}
}  // namespace

ExitStatus run_render(const RenderCommand& command) {
  const auto started = std::chrono::steady_clock::now();
  check_output_path(command.output);
  const bool png = names_png(command.output);
  if (png && command.format == "ascii")
    throw InputError(command.output, 0, 0,
                     "a .png output needs --format svg or --format iso; ASCII is text");
  if (command.compiler.empty() && (command.time_limit > 0 || command.memory_limit_mb > 0))
    throw std::invalid_argument("--time-limit and --memory-limit apply to --compiler");
  const Structure structure = read_structure(command.structure_path, command.input, command.quiet);
  // Drawing the structure takes about as long as reading it did (0.25 s against 0.3 s
  // at 10^6 locations): the compiler's limit keeps that back.
  const double reading_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::optional<MapFile> map_file;
  RenderOptions render;
  if (!command.map_path.empty()) {
    map_file = read_map_file(command.map_path);
    require_same_structure(*map_file, structure, command.map_path);
    render.map = &map_file->map;
  }
  if (!command.changes_from.empty()) {
    const Structure original = read_structure(command.changes_from, command.input, command.quiet);
    if (original.rows() != structure.rows() || original.cols() != structure.cols())
      throw InputError(
          command.changes_from, 1, 1,
          fmt::format("has {} x {} cells, but {} has {} x {}: --changes-from needs the same grid",
                      original.rows(), original.cols(), command.structure_path, structure.rows(),
                      structure.cols()));
    const std::vector<HeightChange> changes = height_changes(original, structure);
    constexpr std::size_t listed = 10;
    render.title = fmt::format("{} change{} from {}", changes.size(),
                               changes.size() == 1 ? "" : "s", command.changes_from);
    for (std::size_t k = 0; k < changes.size(); ++k) {
      render.highlighted.push_back(changes[k].location);
      if (k < listed) render.title += (k ? ", " : ": ") + describe(structure, changes[k]);
    }
    if (changes.size() > listed)
      render.title += fmt::format(" and {} more", changes.size() - listed);
    render.highlight_meaning = "locations changed from " + command.changes_from;
  }
  if (command.format == "svg")
    warn_if_large_svg(structure, render.map || !command.compiler.empty(), command.quiet);
  std::optional<CompileResult> compiled;
  if (!command.compiler.empty()) {
    CompileOptions compile;
    if (command.time_limit > 0)
      compile.time_limit_seconds = std::max(
          1e-3,
          command.time_limit - reading_seconds -
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    compile.memory_limit_kb = command.memory_limit_mb * 1024;
    limit_address_space(command.memory_limit_mb);
    compiled = run_compiler(*builtin_compilers().find(command.compiler), structure, compile);
    if (compiled->map) render.map = &*compiled->map;
    render.highlighted = compiled->highlighted;
    render.highlight_meaning = highlight_meaning(*compiled);
    if (!command.quiet) {
      std::cerr << command.compiler << ": " << to_string(compiled->status) << '\n';
      if (!compiled->reason.empty()) std::cerr << compiled->reason << '\n';
    }
  }
  if (command.format == "iso" && render.map && !iso_layout(structure).arrows && !command.quiet)
    std::cerr << fmt::format(
        "note: the map's arrows are left out of the isometric picture: the top faces "
        "are only {} pixels wide at {} x {}; --format svg draws them\n",
        iso_layout(structure).tile_width, structure.rows(), structure.cols());
  const std::string picture = command.format == "svg"   ? render_svg(structure, render)
                              : command.format == "iso" ? render_iso_svg(structure, render)
                                                        : render_ascii(structure, render);
  if (png)
    write_png(command.output, picture);
  else
    write_output(command.output, picture);
  if (render.map) {
    // A compiled map has passed the validator in run_compiler; a map from a file is checked.
    const ValidationReport report =
        compiled ? ValidationReport{} : validate_map(structure, *render.map);
    if (!command.quiet) {
      std::cerr << "validation: " << report.summary() << '\n';
      for (const std::string& line : report.lines(5)) std::cerr << "  " << line << '\n';
      if (report.valid())
        std::cerr << describe(assess_construction(structure, *render.map), structure) << '\n';
    }
    if (!report.valid()) return ExitStatus::negative_answer;
  }
  if (compiled && compiled->status == CompileStatus::unbuildable) return ExitStatus::unbuildable;
  if (compiled && compiled->status == CompileStatus::undecided) return ExitStatus::undecided;
  return ExitStatus::ok;
}

Command add_render_command(CLI::App& parent) {
  auto options = std::make_shared<RenderCommand>();
  CLI::App* app = parent.add_subcommand(
      "render",
      "Draw a structure, and its map if given, as ASCII art, SVG, or an isometric 3-D SVG "
      "(iso); PNG too (docs/visual.md)");
  app->add_option("STRUCTURE", options->structure_path, "structure file ('-' for stdin)")
      ->required();
  app->add_option("MAP", options->map_path, "map file (termes-map/1 JSON)");
  app->add_option("--compiler", options->compiler,
                  "run this compiler and draw its map, or the locations where it got stuck "
                  "(marked *) and why (on standard error)")
      ->check(CLI::IsMember(builtin_compilers().names()))
      ->excludes(app->get_option("MAP"));
  app->add_option("--changes-from", options->changes_from,
                  "ORIGINAL.txt: mark (*, and orange in SVG and iso) the locations whose heights "
                  "differ from this structure of the same grid, e.g. the input of `termes "
                  "repair`, and list them in the title")
      ->excludes(app->get_option("--compiler"));
  app->add_option(
         "--format", options->format,
         "ascii, svg (flat, heights as shades) or iso (isometric 3-D SVG: bricks stacked per "
         "location, or a height-coloured surface beyond 40 x 40)")
      ->check(CLI::IsMember({"ascii", "svg", "iso"}))
      ->capture_default_str();
  app->add_option("--output", options->output,
                  "write here instead of standard output; a name ending in .png (with --format svg "
                  "or iso) writes a PNG picture, converted by rsvg-convert");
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
  return {app, [options] { return run_render(*options); }};
}

}  // namespace termes::cli
