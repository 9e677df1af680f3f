// The subcommands of `termes`. Each command file defines a struct NAMECommand (what the command
// line said), a function run_NAME(const NAMECommand&) that does the work and returns the exit
// status, and add_NAME_command, which registers the CLI11 subcommand filling the struct.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "front_end.hpp"
#include "progress_line.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/model/structure.hpp"

namespace termes::cli {

using front_end::ExitStatus;
using front_end::stderr_is_terminal;

struct Command {
  CLI::App* app;                    // the subcommand, to see whether it was chosen
  std::function<ExitStatus()> run;  // runs it after parsing (its run_NAME function)
};

Command add_compile_command(CLI::App& parent);
Command add_validate_command(CLI::App& parent);
Command add_generate_command(CLI::App& parent);
Command add_render_command(CLI::App& parent);
Command add_optimize_command(CLI::App& parent);
Command add_simulate_command(CLI::App& parent);
Command add_repair_command(CLI::App& parent);

// The progress line of a compilation or repair: "WHO: PHASE DONE[ of TOTAL]  SECONDS s".
inline void show(front_end::ProgressLine& line, std::string_view who, const CompileProgress& p) {
  if (p.total != 0)
    line.show("{}: {} {} of {}  {:.1f} s", who, p.phase, p.done, p.total, p.seconds);
  else
    line.show("{}: {} {}  {:.1f} s", who, p.phase, p.done, p.seconds);
}

// What a compile result's highlighted locations mean, for the legend of a picture.
inline std::string highlight_meaning(const CompileResult& result) {
  return result.status == CompileStatus::unbuildable
             ? "locations whose conditions conflict (why no map exists)"
             : "locations the compiler could not place (where it got stuck)";
}

// Before an SVG is drawn: a warning on standard error (unless `quiet`) when it will be large,
// since viewers struggle with SVGs of tens of megabytes.
void warn_if_large_svg(const Structure& structure, bool with_map, bool quiet);

// Writes `text` to the file `path`, or to standard output if `path` is empty or "-".
// Throws InputError if the file cannot be written.
void write_output(const std::string& path, const std::string& text);

// Before the work starts: throws InputError if `path` (not empty, not "-") cannot be written,
// e.g. its folder does not exist, so that a long computation does not end in a write error.
void check_output_path(const std::string& path);

// How every command reads a structure: --max-locations, and warnings on standard error.
struct StructureInputOptions {
  std::uint64_t max_locations = 16'777'216;  // grid cells; 4096 x 4096
};
void add_structure_input_options(CLI::App& app, StructureInputOptions& options);
// Reads the structure file (or "-"), printing the reader's warnings (padded short rows) unless
// `quiet`.
Structure read_structure(const std::string& path, const StructureInputOptions& options, bool quiet);

// With a memory limit in megabytes (0: none), also caps the process's address space (twice the
// limit plus 1 GiB, for code, stacks and allocator slack), so that one huge allocation fails
// with std::bad_alloc instead of taking the machine.
void limit_address_space(std::uint64_t memory_limit_mb);

}  // namespace termes::cli
