// `termes compile FILE [--compiler NAME] [--output FILE] [--format json|ascii|svg]
//                      [--time-limit SECONDS]`: exit 0 map, 10 unbuildable, 11 undecided, 2 bad input.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bfd/registry.hpp"
#include "command.hpp"
#include "front_end.hpp"
#include "termes/model/input_error.hpp"
#include "termes/compilers/csp_models/map_csp.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/construction/construction_quality.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

namespace termes::cli {

namespace {

struct CompileCommandOptions {
  std::string structure_path;
  std::string compiler = default_compiler_name;
  std::string output;
  std::string format = "json";
  double time_limit = 0;
  std::uint64_t memory_limit_mb = 0;
  std::uint64_t node_limit = 0;
  std::uint64_t seed = 1;
  std::string variable_ordering;
  std::string value_ordering;
  std::vector<std::string> parameters;
  std::string objective;
  double explain_seconds = 10;
  bool quiet = false;
  bool statistics = false;
  StructureInputOptions input;
};

std::string compiler_list() {
  std::string out;
  for (const Compiler* c : builtin_compilers().compilers()) {
    out += fmt::format("\n  {:<13} {}", c->name(), c->description());
    for (const auto& [name, description] : c->parameters())
      out += fmt::format("\n  {:<13}   --set {}=...: {}", "", name, description);
  }
  return out;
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

Command add_compile_command(CLI::App& parent) {
  auto options = std::make_shared<CompileCommandOptions>();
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
  app->add_option("--variable-ordering", options->variable_ordering,
                  "variable ordering of edge-csp and location-csp: " +
                      join_names(csp_variable_ordering_names) +
                      " (default: the first, the paper's; see docs/compilers.md)");
  app->add_option("--value-ordering", options->value_ordering,
                  "value ordering of edge-csp and location-csp: " +
                      join_names(csp_value_ordering_names) +
                      " (default: the first, the paper's; see docs/compilers.md)");
  app->add_option("--objective", options->objective,
                  "construction (exact's default: among the maps its fast phases find, the one "
                  "robots are estimated to build fastest) or any (the first map found: "
                  "fastest to compile); the same as --set objective=...")
      ->check(CLI::IsMember({"construction", "any"}));
  app->add_option("--set", options->parameters,
                  "NAME=VALUE: a parameter of the compiler (listed below); may be repeated");
  app->add_option("--explain-seconds", options->explain_seconds,
                  "sat and exact: seconds for shrinking the reason of 'unbuildable' to a small "
                  "set of conflicting locations; 0: no shrinking")
      ->check(front_end::non_negative_number())
      ->capture_default_str();
  app->add_flag("--quiet", options->quiet, "no summary line and no progress display");
  add_structure_input_options(*app, options->input);
  app->add_flag("--statistics", options->statistics,
                "also print the compiler's counters on standard error, one 'name: value' per line");
  return {app, [options] {
            check_output_path(options->output);
            options->input.quiet = options->quiet;
            const Structure structure = read_structure(options->structure_path, options->input);
            if (const std::string problem = structure_problem(structure); !problem.empty())
              throw InputError(options->structure_path, 1, 1, problem);
            if (options->format == "svg") warn_if_large_svg(structure, true, options->quiet);
            const Compiler& compiler = *builtin_compilers().find(options->compiler);
            if (!compiler.takes_search_orderings() &&
                (!options->variable_ordering.empty() || !options->value_ordering.empty()))
              throw std::invalid_argument(
                  "--variable-ordering and --value-ordering choose the search order of edge-csp "
                  "and location-csp; " + compiler.name() + " has no such orderings");
            CompileOptions compile;
            compile.time_limit_seconds = options->time_limit;
            compile.memory_limit_kb = options->memory_limit_mb * 1024;
            limit_address_space(options->memory_limit_mb);
            if (!options->quiet && stderr_is_terminal() && options->time_limit == 0 &&
                compiler.is_complete())
              std::cerr << fmt::format(
                  "{}: no time limit; on hard structures this can take a long time (--time-limit "
                  "SECONDS bounds it, Ctrl-C stops it)\n",
                  compiler.name());
            compile.node_limit = options->node_limit;
            compile.seed = options->seed;
            compile.variable_ordering = options->variable_ordering;
            compile.value_ordering = options->value_ordering;
            compile.explanation_seconds = options->explain_seconds;
            compile.parameters = front_end::parse_parameters(options->parameters);
            if (!options->objective.empty()) {
              const auto known = compiler.parameters();
              if (std::none_of(known.begin(), known.end(),
                               [](const auto& p) { return p.first == "objective"; }))
                throw std::invalid_argument(fmt::format(
                    "--objective: {} has no choice among maps (only exact has)", compiler.name()));
              compile.parameters["objective"] = options->objective;
            }
            const bool show_progress = !options->quiet && stderr_is_terminal();
            if (show_progress)
              compile.progress = [&](const CompileProgress& p) {
                std::fprintf(stderr, "\r%s: %.*s %llu%s%s  %.1f s   ", compiler.name().c_str(),
                             static_cast<int>(p.phase.size()), p.phase.data(),
                             static_cast<unsigned long long>(p.done), p.total ? " of " : "",
                             p.total ? std::to_string(p.total).c_str() : "", p.seconds);
                std::fflush(stderr);
              };
            CompileResult result;
            try {
              result = run_compiler(compiler, structure, compile);
            } catch (const std::bad_alloc&) {
              if (options->memory_limit_mb == 0) throw;
              result.status = CompileStatus::undecided;
              result.reason = fmt::format(
                  "memory limit of {} MB reached (an allocation was refused)",
                  options->memory_limit_mb);
            }
            if (show_progress) std::fprintf(stderr, "\r\033[K");

            RenderOptions render;
            render.highlighted = result.highlighted;
            render.highlight_meaning = highlight_meaning(result);
            if (result.map) render.map = &*result.map;
            if (result.map && options->format == "json") {
              write_output(options->output, format_map_json(structure, *result.map,
                                                            statistics_json(compiler, result)));
            } else if (options->format == "ascii") {
              write_output(options->output, render_ascii(structure, render));
            } else if (options->format == "svg") {
              write_output(options->output, render_svg(structure, render));
            }
            if (!options->quiet) {
              std::string summary = fmt::format(
                  "{}: {} ({} locations) in {:.3f} s, {} nodes", compiler.name(),
                  to_string(result.status), structure.location_count(),
                  result.statistics.seconds, result.statistics.nodes);
              if (result.map)
                summary += "; validation: " + validate_map(structure, *result.map).summary();
              std::cerr << summary << '\n';
              if (!result.reason.empty()) std::cerr << result.reason << '\n';
              // How fast robots would build along this map (docs/simulation.md).
              if (result.map)
                std::cerr << describe(assess_construction(structure, *result.map), structure)
                          << '\n';
            }
            if (options->statistics) {
              std::cerr << fmt::format("seconds: {}\nvalidation_seconds: {}\npeak_rss_kb: {}\n",
                                       result.statistics.seconds,
                                       result.statistics.validation_seconds,
                                       result.statistics.peak_rss_kb);
              for (const auto& [key, value] : result.statistics.extra)
                std::cerr << key << ": " << value << '\n';
            }
            switch (result.status) {
              case CompileStatus::map: return exit_ok;
              case CompileStatus::unbuildable: return exit_unbuildable;
              case CompileStatus::undecided: return exit_undecided;
            }
            return exit_internal_error;
          }};
}

}  // namespace termes::cli
