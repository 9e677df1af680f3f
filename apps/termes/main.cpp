// `termes`: compile, validate, generate, render and repair TERMES structures (docs/guide.md).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>

#include "command.hpp"
#include "front_end.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"

namespace termes::cli {

void warn_if_large_svg(const Structure& structure, bool with_map, bool quiet) {
  // Measured on 100 x 100 random-buildable: 430 bytes per location with the map's arrows, 200
  // without.
  constexpr double warn_above_bytes = 20e6;
  const double bytes = static_cast<double>(structure.location_count()) * (with_map ? 430 : 200);
  if (quiet || bytes <= warn_above_bytes) return;
  std::cerr << fmt::format(
      "warning: the SVG of {} x {} cells will be about {:.0f} MB, more than most viewers "
      "draw comfortably; --format ascii is about 20 times smaller\n",
      structure.rows(), structure.cols(), bytes / 1e6);
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, 0, 0, "cannot open the output file for writing");
  out << text;
  if (!out.flush()) throw InputError(path, 0, 0, "cannot write the output file");
}

void check_output_path(const std::string& path) {
  if (path.empty() || path == "-") return;
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(path, error))
    throw InputError(path, 0, 0, "is a directory; expected a file name to write");
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, error))
    throw InputError(
        path, 0, 0,
        fmt::format("cannot write here: the folder '{}' does not exist", folder.string()));
  if (access(folder.empty() ? "." : folder.c_str(), W_OK) != 0)
    throw InputError(path, 0, 0,
                     fmt::format("cannot write here: the folder '{}' is not writable",
                                 folder.empty() ? "." : folder.string()));
  if (fs::exists(path, error) && access(path.c_str(), W_OK) != 0)
    throw InputError(path, 0, 0, "cannot write here: the file is not writable");
}

void add_structure_input_options(CLI::App& app, StructureInputOptions& options) {
  app.add_option("--max-locations", options.max_locations,
                 "refuse structures whose grid (rows x columns) has more cells than this")
      ->check(front_end::whole_number(1, 0xFFFFFFFFull))
      ->capture_default_str();
}

Structure read_structure(const std::string& path, const StructureInputOptions& options,
                         bool quiet) {
  std::vector<std::string> warnings;
  StructureReadOptions read;
  read.max_cells = options.max_locations;
  read.warnings = &warnings;
  Structure structure = read_structure_file(path, read);
  if (!quiet)
    for (const std::string& warning : warnings) std::cerr << "warning: " << warning << '\n';
  return structure;
}

void limit_address_space(std::uint64_t memory_limit_mb) {
  if (memory_limit_mb == 0) return;
  const rlim_t bytes = static_cast<rlim_t>((2 * memory_limit_mb + 1024) * 1024 * 1024);
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0) return;
  if (limit.rlim_max != RLIM_INFINITY && bytes > limit.rlim_max) return;
  limit.rlim_cur = bytes;
  setrlimit(RLIMIT_AS, &limit);
}

}  // namespace termes::cli

int main(int argc, char** argv) {
  using namespace termes::cli;
  CLI::App app{"termes: compile, check and draw maps for TERMES robot structures", "termes"};
  termes::front_end::set_common_flags(app, "termes");
  app.require_subcommand(1);
  const std::vector<Command> commands{add_compile_command(app),  add_validate_command(app),
                                      add_generate_command(app), add_render_command(app),
                                      add_optimize_command(app), add_simulate_command(app),
                                      add_repair_command(app)};
  if (const auto status = termes::front_end::parse(app, argc, argv))
    return termes::front_end::exit_code(*status);
  return termes::front_end::run<termes::InputError>("termes", [&] {
    for (const Command& command : commands)
      if (command.app->parsed()) return command.run();
    return ExitStatus::bad_input;  // not reached: parse requires one subcommand
  });
}
