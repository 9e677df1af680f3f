// csp-examples: example models solved by the generic CSP engine (csp/).
//
//   csp-examples nqueens N [--all] [--ordering input|mrv|domdeg] [--propagation fc|mac] ...
//   csp-examples colouring [GRAPH] [--colours K] [--all] ...   (australia, petersen, or a DIMACS file)
//   csp-examples sudoku [FILE] [--bundled NAME] [--all] ...
//
// Every subcommand prints `solutions=K nodes=A failures=B seconds=T` as its last line
// (docs/guide.md). Bad input or usage: a message on standard error and exit status 2.

#include <CLI/CLI.hpp>

#include <fmt/core.h>
#include "front_end.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csp/csp.hpp"
#include "example_models.hpp"

namespace {

using termes::front_end::ExitStatus;

// The search options every subcommand offers.
struct SearchArguments {
  bool all = false;
  csp::VariableOrder ordering = csp::VariableOrder::smallest_domain;
  csp::Propagation propagation = csp::Propagation::forward_checking;
  csp::Branching branching = csp::Branching::binary;
  csp::ValueOrder values = csp::ValueOrder::ascending;
  bool root_arc_consistency = false;
  std::uint64_t node_limit = 0;
  double time_limit = 0.0;
  bool print_solutions = false;
  bool quiet = false;
};

// Adds `--name WORD` where WORD is one of the keys of `choices`, stored as the mapped value.
template <class Enum>
void add_choice(CLI::App& command, const std::string& name, Enum& target,
                const std::map<std::string, Enum>& choices, const std::string& description,
                const std::string& default_word) {
  std::vector<std::string> words;
  for (const auto& entry : choices) words.push_back(entry.first);
  command
      .add_option_function<std::string>(
          name, [&target, choices](const std::string& word) { target = choices.at(word); },
          description)
      ->check(CLI::IsMember(words))
      ->default_str(default_word);
}

void add_search_options(CLI::App& command, SearchArguments& arguments) {
  command.add_flag("--all", arguments.all, "Enumerate all solutions (default: stop at the first)");
  // The names of `termes compile --variable-ordering`, and the short ones of earlier versions.
  add_choice(command, "--ordering", arguments.ordering,
             {{"input", csp::VariableOrder::input},
              {"smallest-domain", csp::VariableOrder::smallest_domain},
              {"mrv", csp::VariableOrder::smallest_domain},
              {"domain-over-degree", csp::VariableOrder::domain_over_degree},
              {"domdeg", csp::VariableOrder::domain_over_degree}},
             "Variable ordering: input (lowest index), smallest-domain or mrv (lowest index on "
             "ties), domain-over-degree or domdeg (domain/degree, lowest index on ties)",
             "smallest-domain");
  add_choice(
      command, "--propagation", arguments.propagation,
      {{"fc", csp::Propagation::forward_checking}, {"mac", csp::Propagation::arc_consistency}},
      "fc (forward checking) or mac (maintain arc consistency, AC-3)", "fc");
  add_choice(command, "--branching", arguments.branching,
             {{"binary", csp::Branching::binary}, {"dway", csp::Branching::d_way}},
             "binary (x=v | x!=v, as Gecode) or dway (one child per value)", "binary");
  add_choice(command, "--values", arguments.values,
             {{"ascending", csp::ValueOrder::ascending},
              {"asc", csp::ValueOrder::ascending},
              {"descending", csp::ValueOrder::descending},
              {"desc", csp::ValueOrder::descending},
              {"least-constraining", csp::ValueOrder::least_constraining},
              {"lcv", csp::ValueOrder::least_constraining}},
             "Value ordering (as termes compile --value-ordering): ascending (asc), descending "
             "(desc), least-constraining (lcv; smaller value on ties)",
             "ascending");
  command.add_flag("--root-ac", arguments.root_arc_consistency,
                   "Run AC-3 once at the root (implied by --propagation mac)");
  command.add_option("--node-limit", arguments.node_limit, "Stop after this many nodes (0: none)")
      ->check(termes::front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()));
  command
      .add_option("--time-limit", arguments.time_limit, "Stop after this many seconds (0: none)")
      ->check(termes::front_end::non_negative_number());
  command.add_flag("--quiet", arguments.quiet,
                   "Only the last line (solutions=... nodes=...), no solution and no statistics");
  command.add_flag("--print", arguments.print_solutions,
                   "Print every solution found (with --all, possibly many lines)");
}

csp::SolveOptions to_solve_options(const SearchArguments& arguments) {
  csp::SolveOptions options;
  options.propagation = arguments.propagation;
  options.root_arc_consistency = arguments.root_arc_consistency;
  options.branching = arguments.branching;
  options.variable_order = arguments.ordering;
  options.value_order = arguments.values;
  if (!arguments.all) options.limits.solutions = 1;
  if (arguments.node_limit > 0) options.limits.nodes = arguments.node_limit;
  if (arguments.time_limit > 0) options.limits.seconds = arguments.time_limit;
  return options;
}

// Solves `model`, printing each solution with `print` when asked, then the summary lines.
// Returns the exit status: 0 a solution was found (or, with --all, the search ended), 1 no
// solution exists, 11 a limit stopped the search first.
template <class PrintSolution>
ExitStatus solve_and_report(csp::Model& model, const SearchArguments& arguments,
                            PrintSolution print) {
  csp::SolveOptions options = to_solve_options(arguments);
  bool printed_one = false;
  options.on_solution = [&](const csp::DomainView& solution) {
    if (!arguments.quiet && (arguments.print_solutions || !printed_one)) {
      print(solution);
      printed_one = true;
    }
    return true;
  };
  csp::Solver solver(model);
  const csp::SolveResult result = solver.solve(options);
  const csp::Statistics& s = result.statistics;
  if (!arguments.quiet) {
    fmt::print("search: propagation={} ordering={} branching={} values={} status={}\n",
               csp::to_string(options.propagation), csp::to_string(options.variable_order),
               csp::to_string(options.branching), csp::to_string(options.value_order),
               csp::to_string(result.status));
    fmt::print(
        "statistics: backtracks={} revisions={} constraint_checks={} propagator_runs={} "
        "max_depth={}\n",
        s.backtracks, s.revisions, s.constraint_checks, s.propagator_runs, s.max_depth);
  }
  fmt::print("solutions={} nodes={} failures={} seconds={:.6f}\n", s.solutions, s.nodes, s.failures,
             s.seconds);
  switch (result.status) {
    case csp::SearchStatus::solution_limit:
    case csp::SearchStatus::stopped_by_callback:
      return ExitStatus::ok;
    case csp::SearchStatus::exhausted:
      return s.solutions > 0 ? ExitStatus::ok : ExitStatus::negative_answer;
    case csp::SearchStatus::node_limit:
    case csp::SearchStatus::time_limit:
    case csp::SearchStatus::cancelled:
      return ExitStatus::undecided;
  }
  return ExitStatus::internal_error;
}

std::string read_input(const std::string& path) {
  if (path == "-") {
    std::ostringstream text;
    text << std::cin.rdbuf();
    return text.str();
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument(path + ": cannot open the file for reading");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

ExitStatus run_nqueens(int n, const SearchArguments& arguments) {
  csp::Model model = csp_examples::make_queens_model(n);
  if (!arguments.quiet)
    fmt::print("nqueens: n={} variables={} binary_constraints={}\n", n, model.variable_count(),
               model.binary_constraints().size());
  return solve_and_report(model, arguments, [n](const csp::DomainView& solution) {
    std::string line = "solution: columns";
    for (std::uint32_t row = 0; row < static_cast<std::uint32_t>(n); ++row) {
      line += " " + std::to_string(solution.value(csp::Variable{row}));
    }
    fmt::print("{}\n", line);
  });
}

ExitStatus run_colouring(const std::string& graph_name, int colours,
                         const SearchArguments& arguments) {
  csp_examples::Graph graph;
  if (graph_name == "australia")
    graph = csp_examples::australia_graph();
  else if (graph_name == "petersen")
    graph = csp_examples::petersen_graph();
  else
    graph = csp_examples::parse_dimacs_graph(read_input(graph_name), graph_name);
  csp::Model model = csp_examples::make_colouring_model(graph, colours);
  if (!arguments.quiet)
    fmt::print("colouring: graph={} vertices={} edges={} colours={}\n", graph.name,
               graph.vertex_names.size(), graph.edges.size(), colours);
  return solve_and_report(model, arguments, [&](const csp::DomainView& solution) {
    std::string line = "solution:";
    for (std::uint32_t v = 0; v < graph.vertex_names.size(); ++v) {
      line += " " + graph.vertex_names[v] + "=" + std::to_string(solution.value(csp::Variable{v}));
    }
    fmt::print("{}\n", line);
  });
}

ExitStatus run_sudoku(const std::string& file, const std::string& bundled,
                      const SearchArguments& arguments) {
  std::string text;
  std::string source = file;
  if (file.empty()) {
    source = "bundled:" + bundled;
    for (const auto& [name, puzzle] : csp_examples::bundled_sudokus())
      if (name == bundled) text = puzzle;
    if (text.empty()) {
      std::string names;
      for (const auto& entry : csp_examples::bundled_sudokus())
        names += (names.empty() ? "" : ", ") + entry.first;
      throw std::invalid_argument("--bundled: unknown puzzle '" + bundled + "' (expected one of " +
                                  names + ")");
    }
  } else {
    text = read_input(file);
  }
  const csp_examples::SudokuGrid grid = csp_examples::parse_sudoku(text, source);
  csp::Model model = csp_examples::make_sudoku_model(grid);
  if (!arguments.quiet)
    fmt::print("sudoku: puzzle={} givens={}\n", source,
               81 - std::count(grid.begin(), grid.end(), 0));
  return solve_and_report(model, arguments, [](const csp::DomainView& solution) {
    fmt::print("solution:\n");
    for (std::uint32_t row = 0; row < 9; ++row) {
      std::string line;
      for (std::uint32_t column = 0; column < 9; ++column) {
        line += std::to_string(solution.value(csp::Variable{row * 9 + column}));
      }
      fmt::print("{}\n", line);
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Example models solved by the TERMES generic CSP engine (csp/)", "csp-examples"};
  termes::front_end::set_common_flags(app, "csp-examples");
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");

  SearchArguments queens_arguments;
  int queens = 0;
  CLI::App* nqueens =
      app.add_subcommand("nqueens", "N-Queens: one queen per row, binary constraints");
  nqueens->add_option("N", queens, "Board size")->required()->check(CLI::Range(1, 10000));
  add_search_options(*nqueens, queens_arguments);

  SearchArguments colouring_arguments;
  std::string graph = "australia";
  int colours = 3;
  CLI::App* colouring = app.add_subcommand("colouring", "Graph colouring (alias: coloring)");
  colouring->alias("coloring");
  colouring
      ->add_option("GRAPH", graph,
                   "australia, petersen, or a DIMACS edge file ('-': standard input)")
      ->default_str("australia");
  colouring->add_option("--colours,--colors", colours, "Number of colours")
      ->default_str("3")
      ->check(CLI::Range(1, 1000000));
  add_search_options(*colouring, colouring_arguments);

  SearchArguments sudoku_arguments;
  std::string sudoku_file;
  std::string bundled = "wikipedia";
  CLI::App* sudoku = app.add_subcommand("sudoku", "Sudoku: 81 cells, binary disequalities");
  sudoku->add_option("FILE", sudoku_file,
                     "Puzzle file: 81 cells, 1-9 given, '.' '0' '_' empty, '#' comments "
                     "('-': standard input; default: a bundled puzzle)");
  sudoku->add_option("--bundled", bundled, "Bundled puzzle when no FILE: wikipedia, escargot")
      ->default_str("wikipedia");
  add_search_options(*sudoku, sudoku_arguments);

  if (const auto status = termes::front_end::parse(app, argc, argv))
    return termes::front_end::exit_code(*status);
  return termes::front_end::run("csp-examples", [&] {
    if (nqueens->parsed()) return run_nqueens(queens, queens_arguments);
    if (colouring->parsed()) return run_colouring(graph, colours, colouring_arguments);
    if (sudoku->parsed()) return run_sudoku(sudoku_file, bundled, sudoku_arguments);
    return ExitStatus::bad_input;
  });
}
