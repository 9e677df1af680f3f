// The subcommands of `termes`. Each command file defines one add_*_command function that
// registers a CLI11 subcommand and returns how to run it.
#pragma once

#include <functional>
#include <memory>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "front_end.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/model/structure.hpp"

namespace termes::cli {

// Exit statuses (docs/guide.md, "Exit statuses"; front_end.hpp).
using front_end::exit_bad_input;
using front_end::exit_internal_error;
using front_end::exit_ok;
using front_end::exit_out_of_memory;
using front_end::exit_unbuildable;
using front_end::exit_undecided;
inline constexpr int exit_invalid_map = front_end::exit_negative_answer;

struct Command {
  CLI::App* app;             // the subcommand, to see whether it was chosen
  std::function<int()> run;  // runs it after parsing; returns the exit status
};

Command add_compile_command(CLI::App& parent);
Command add_validate_command(CLI::App& parent);
Command add_generate_command(CLI::App& parent);
Command add_render_command(CLI::App& parent);
Command add_optimize_command(CLI::App& parent);
Command add_simulate_command(CLI::App& parent);
Command add_repair_command(CLI::App& parent);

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
  bool quiet = false;                        // no warnings (set from the command's --quiet)
};
void add_structure_input_options(CLI::App& app, StructureInputOptions& options);
// Reads the structure file (or "-"), printing the reader's warnings (padded short rows).
Structure read_structure(const std::string& path, const StructureInputOptions& options);

// With a memory limit in megabytes (0: none), also caps the process's address space (twice the
// limit plus 1 GiB, for code, stacks and allocator slack), so that one huge allocation fails
// with std::bad_alloc instead of taking the machine.
void limit_address_space(std::uint64_t memory_limit_mb);

// True if standard error is a terminal (progress displays only then).
bool stderr_is_terminal();

}  // namespace termes::cli
