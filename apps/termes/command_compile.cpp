// `termes compile FILE [--compiler NAME] [--output FILE] [--format json|ascii|svg]
//                      [--time-limit SECONDS]`: exit 0 map, 10 unbuildable, 11 undecided, 2 bad input.
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bfd/registry.hpp"
#include "command.hpp"
#include "front_end.hpp"
#include "termes/construction/construction_quality.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/validator.hpp"
#include "termes/repair/repair.hpp"

namespace termes::cli {

namespace {

struct CompileCommand {
  std::string structure_path;
  std::string compiler = default_compiler_name;
  std::string output;
  std::string format = "json";
  double time_limit = 0;
  std::uint64_t memory_limit_mb = 0;
  std::uint64_t node_limit = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> parameters;  // --set NAME=VALUE
  // The values of the option flags (option_flags) given, by option name.
  std::map<std::string, std::string, std::less<>> flagged_options;
  bool quiet = false;
  bool statistics = false;
  // After "unbuildable": seconds for finding a repair to suggest (termes repair --allow-add).
  double suggest_seconds = 1;
  StructureInputOptions input;
};

// The flags of `termes compile` that set one declared compiler option each (as --set NAME=VALUE
// does). `lacking` says, for the message, what a compiler that does not declare it has not.
struct OptionFlag {
  const char* flag;
  const char* option;
  const char* lacking;
};
constexpr OptionFlag option_flags[] = {
    {"--variable-ordering", "variable-ordering", "such orderings"},
    {"--value-ordering", "value-ordering", "such orderings"},
    {"--objective", "objective", "choice among maps"},
    {"--explain-seconds", "explain-seconds", "explanation to shrink"},
};

// The compilers that declare `option`, as "a and b"; the first declaration in `first`.
std::string declaring_compilers(std::string_view option, const CompilerOption** first) {
  std::vector<std::string> names;
  for (const Compiler* c : builtin_compilers().compilers())
    if (const CompilerOption* declared = find_option(*c, option)) {
      if (names.empty() && first) *first = declared;
      names.push_back(c->name());
    }
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return out;
}

// The help of an option flag, from the option's declaration.
std::string option_flag_help(const OptionFlag& flag) {
  const CompilerOption* declared = nullptr;
  const std::string compilers = declaring_compilers(flag.option, &declared);
  return fmt::format("{}: {}; the same as --set {}=VALUE", compilers, option_help(*declared),
                     flag.option);
}

// The compilers with their declared options, for the end of --help.
std::string compiler_list() {
  std::string out;
  for (const Compiler* c : builtin_compilers().compilers()) {
    out += fmt::format("\n  {:<13} {}", c->name(), c->description());
    for (const CompilerOption& option : c->declared_options())
      out += fmt::format("\n  {:<13}   --set {}=...: {}", "", option.name, option_help(option));
  }
  return out;
}

// The compiler's options from --set and the option flags; the values are checked by
// run_compiler. Throws std::invalid_argument for an option flag the compiler does not declare.
std::map<std::string, std::string, std::less<>> compiler_options(const Compiler& compiler,
                                                                 const CompileCommand& command) {
  auto options = front_end::parse_parameters(command.parameters);
  for (const OptionFlag& flag : option_flags) {
    const auto given = command.flagged_options.find(flag.option);
    if (given == command.flagged_options.end()) continue;
    if (!find_option(compiler, flag.option)) {
      const std::string declaring = declaring_compilers(flag.option, nullptr);
      throw std::invalid_argument(
          fmt::format("{}: {} has no {} (only {} {})", flag.flag, compiler.name(), flag.lacking,
                      declaring, declaring.find(" and ") == std::string::npos ? "has" : "have"));
    }
    options[flag.option] = given->second;
  }
  return options;
}

nlohmann::json statistics_json(const Compiler& compiler, const CompileResult& result) {
  nlohmann::json extra = {{"compiler", compiler.name()},
                          {"seconds", result.statistics.seconds},
                          {"nodes", result.statistics.nodes},
                          {"failures", result.statistics.failures}};
  for (const auto& [key, value] : result.statistics.extra) extra["statistics"][key] = value;
  return extra;
}

}  // namespace

ExitStatus run_compile(const CompileCommand& command) {
  check_output_path(command.output);
  const Structure structure = read_structure(command.structure_path, command.input, command.quiet);
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw InputError(command.structure_path, 1, 1, problem);
  if (command.format == "svg") warn_if_large_svg(structure, true, command.quiet);
  const Compiler& compiler = *builtin_compilers().find(command.compiler);
  CompileOptions compile;
  compile.parameters = compiler_options(compiler, command);
  compile.time_limit_seconds = command.time_limit;
  compile.memory_limit_kb = command.memory_limit_mb * 1024;
  limit_address_space(command.memory_limit_mb);
  if (!command.quiet && stderr_is_terminal() && command.time_limit == 0 && compiler.is_complete())
    std::cerr << fmt::format(
        "{}: no time limit; on hard structures this can take a long time (--time-limit "
        "SECONDS bounds it, Ctrl-C stops it)\n",
        compiler.name());
  compile.node_limit = command.node_limit;
  compile.seed = command.seed;
  auto progress = front_end::ProgressLine::on_terminal(command.quiet);
  if (progress.enabled())
    compile.progress = [&](const CompileProgress& p) { show(progress, compiler.name(), p); };
  CompileResult result;
  try {
    result = run_compiler(compiler, structure, compile);
  } catch (const std::bad_alloc&) {
    if (command.memory_limit_mb == 0) throw;
    result.status = CompileStatus::undecided;
    result.reason = fmt::format("memory limit of {} MB reached (an allocation was refused)",
                                command.memory_limit_mb);
  }
  progress.clear();

  RenderOptions render;
  render.highlighted = result.highlighted;
  render.highlight_meaning = highlight_meaning(result);
  if (result.map) render.map = &*result.map;
  if (result.map && command.format == "json") {
    write_output(command.output,
                 format_map_json(structure, *result.map, statistics_json(compiler, result)));
  } else if (command.format == "ascii") {
    write_output(command.output, render_ascii(structure, render));
  } else if (command.format == "svg") {
    write_output(command.output, render_svg(structure, render));
  }
  if (!command.quiet) {
    // The decision and its explanation apart: a verdict of milliseconds may take a second to
    // explain.
    const CompileStatistics& stats = result.statistics;
    std::string summary = fmt::format(
        "{}: {} ({} locations) in {:.3f} s, {} nodes", compiler.name(), to_string(result.status),
        structure.location_count(), stats.seconds - stats.explanation_seconds, stats.nodes);
    if (stats.explanation_seconds > 0)
      summary += fmt::format("; explained in {:.3f} s", stats.explanation_seconds);
    // run_compiler has validated the map: an invalid one would have been an internal error.
    if (result.map) summary += "; validation: " + ValidationReport{}.summary();
    std::cerr << summary << '\n';
    if (!result.reason.empty()) std::cerr << result.reason << '\n';
    // What a designer can change: a repair found within a small budget.
    if (result.status == CompileStatus::unbuildable && command.suggest_seconds > 0) {
      const auto begin = std::chrono::steady_clock::now();
      if (const auto suggestion = suggest_repair(
              structure, *builtin_compilers().find(default_compiler_name), command.suggest_seconds))
        std::cerr << fmt::format(
            "suggestion: {} (found in {:.2f} s)\n", suggestion->text,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    }
    // How fast robots would build along this map (docs/simulation.md).
    if (result.map)
      std::cerr << describe(assess_construction(structure, *result.map), structure) << '\n';
  }
  if (command.statistics) {
    std::cerr << fmt::format(
        "seconds: {}\nexplanation_seconds: {}\nvalidation_seconds: {}\npeak_rss_kb: {}\n",
        result.statistics.seconds, result.statistics.explanation_seconds,
        result.statistics.validation_seconds, result.statistics.peak_rss_kb);
    for (const auto& [key, value] : result.statistics.extra)
      std::cerr << key << ": " << value << '\n';
  }
  switch (result.status) {
    case CompileStatus::map:
      return ExitStatus::ok;
    case CompileStatus::unbuildable:
      return ExitStatus::unbuildable;
    case CompileStatus::undecided:
      return ExitStatus::undecided;
  }
  return ExitStatus::internal_error;
}

Command add_compile_command(CLI::App& parent) {
  auto options = std::make_shared<CompileCommand>();
  CLI::App* app = parent.add_subcommand("compile", "Compile a structure into a map");
  app->footer("Compilers:" + compiler_list() +
              "\nExit status: 0 map written; 10 proved unbuildable; 11 undecided (a limit was "
              "reached, or an incomplete compiler found no map); 2 bad input.");
  app->add_option("FILE", options->structure_path, "structure file ('-' for standard input)")
      ->required();
  app->add_option("--compiler", options->compiler, "compiler name (see below)")
      ->check(CLI::IsMember(builtin_compilers().names()))
      ->capture_default_str();
  app->add_option("--output", options->output, "write the map here instead of standard output");
  app->add_option("--format", options->format, "json, ascii or svg")
      ->check(CLI::IsMember({"json", "ascii", "svg"}))
      ->capture_default_str();
  app->add_option("--time-limit", options->time_limit, "seconds; 0 means no limit")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_option("--suggest-seconds", options->suggest_seconds,
                  "when no map exists: seconds for finding the fewest changes that make the "
                  "structure buildable (heights, holes made locations) to suggest, after the "
                  "verdict and outside --time-limit; 0: no suggestion")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_option("--memory-limit", options->memory_limit_mb,
                  "megabytes of memory for the whole process; past it the compiler stops with "
                  "'undecided: memory limit' (exit 11); 0 means no limit")
      ->check(front_end::whole_number(0, 1u << 30))
      ->capture_default_str();
  app->add_option("--node-limit", options->node_limit,
                  "search nodes of the search-based compilers; 0 means no limit")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--seed", options->seed,
                  "seed of the SAT solver's random choices (sat, and exact when it gets to "
                  "its SAT phase; the other compilers make none): another seed, another search "
                  "and perhaps another map")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--set", options->parameters,
                  "NAME=VALUE: a parameter of the compiler (listed below); may be repeated");
  // Each sets the compiler option of its name; compiler_options refuses it for a compiler
  // that does not declare that option.
  for (const OptionFlag& flag : option_flags)
    app->add_option_function<std::string>(
        flag.flag,
        [options, flag](const std::string& value) {
          options->flagged_options[flag.option] = value;
        },
        option_flag_help(flag));
  app->add_flag("--quiet", options->quiet, "no summary line and no progress display");
  add_structure_input_options(*app, options->input);
  app->add_flag("--statistics", options->statistics,
                "also print the compiler's counters on standard error, one 'name: value' per line");
  return {app, [options] { return run_compile(*options); }};
}

}  // namespace termes::cli
