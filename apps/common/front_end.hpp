// What every command-line front end does the same way: parse with CLI11, validate numbers with
// human messages, and turn errors into the exit statuses of docs/guide.md ("Exit statuses") with
// a message on standard error. Header-only, for the programs in apps/ (libraries never print or
// exit).
#pragma once

#include <cstdio>
#include <exception>
#include <functional>
#include <ios>
#include <iostream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace termes::front_end {

// The exit statuses every program shares (docs/guide.md, "Exit statuses"): what every command
// of termes, termes-bench and csp-examples returns.
enum class ExitStatus : int {
  ok = 0,
  // A negative answer that is not an error: validate, an invalid map; simulate, a run that did
  // not complete; csp-examples, no solution; termes-bench, a run that crashed.
  negative_answer = 1,
  bad_input = 2,       // bad input, usage, or a file that cannot be used
  internal_error = 3,  // a bug: please report it with the input
  unbuildable = 10,
  undecided = 11,      // a limit was reached (time, nodes, memory)
  out_of_memory = 12,  // the machine ran out of memory (no --memory-limit)
};

// The status as the process's exit code.
constexpr int exit_code(ExitStatus status) { return static_cast<int>(status); }

// The exit statuses as the last lines of every --help.
inline constexpr const char* exit_status_help =
    "Exit statuses (every program): 0 success; 1 a negative answer (validate: invalid map; "
    "simulate: a run did not complete); 2 bad input, usage or a file that cannot be used; 3 "
    "internal error (a bug); 10 unbuildable; 11 undecided (a limit was reached, or an incomplete "
    "compiler found no map); 12 out of memory.";

// --version ("PROGRAM VERSION") and the exit statuses at the end of --help: the same for every
// program.
inline void set_common_flags(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", program + " " + TERMES_VERSION);
  app.footer(exit_status_help);
}

// Parses the command line. Returns nothing to go on, or the exit status: ok after --help or
// --version (printed), bad_input for a usage error (explained; an unknown subcommand by name).
inline std::optional<ExitStatus> parse(CLI::App& app, int argc, char** argv) {
  if (!app.get_subcommands({}).empty() && argc >= 2 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      found |= sub->check_name(word);
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) {
      std::cerr << app.get_name() << ": unknown subcommand '" << word.substr(0, 40)
                << "'; expected one of: " << known << "\nRun with --help for more information.\n";
      return ExitStatus::bad_input;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e);
    return ExitStatus::ok;
  } catch (const CLI::CallForAllHelp& e) {
    app.exit(e);
    return ExitStatus::ok;
  } catch (const CLI::CallForVersion& e) {
    app.exit(e);
    return ExitStatus::ok;
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return ExitStatus::bad_input;
  }
  return std::nullopt;
}

// A whole number within [low, high] for a CLI11 option: a human message instead of CLI11's
// conversion errors, and no silent wrap-around of negative numbers into unsigned ones.
inline CLI::Validator whole_number(std::uint64_t low, std::uint64_t high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        const auto range = [&] {
          return high == std::numeric_limits<std::uint64_t>::max()
                     ? "a whole number of at least " + std::to_string(low)
                     : "a whole number from " + std::to_string(low) + " to " + std::to_string(high);
        };
        const std::string shown = text.size() > 24 ? text.substr(0, 24) + "..." : text;
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "expected " + range() + ", got '" + shown + "'";
        if (text.size() > 20)
          return "expected " + range() + ", got a number with " + std::to_string(text.size()) +
                 " digits";
        const unsigned long long value = std::stoull(text);  // at most 20 digits: may overflow
        if (text.size() == 20 && text > "18446744073709551615")
          return "expected " + range() + ", got a number too large";
        if (value < low || value > high) return "expected " + range() + ", got " + text;
        return {};
      },
      high == std::numeric_limits<std::uint64_t>::max()
          ? "INT>=" + std::to_string(low)
          : "INT in [" + std::to_string(low) + " - " + std::to_string(high) + "]");
}

// A number of seconds (or other non-negative quantity) for a CLI11 option, with a short message.
inline CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string shown = text.size() > 24 ? text.substr(0, 24) + "..." : text;
        try {
          std::size_t used = 0;
          const double value = std::stod(text, &used);
          if (used == text.size() && value >= 0 && value < 1e15) return {};
        } catch (const std::exception&) {
        }
        return "expected a non-negative number, got '" + shown + "'";
      },
      "NUMBER>=0");
}

// Runs the program's work (returning an ExitStatus) and maps what escapes it: bad input
// (std::invalid_argument, or any exception whose what() already says "FILE:LINE:COL: ...", e.g.
// termes::InputError, which the caller lists in `InputErrors`) exits 2; out of memory 12;
// everything else is an internal error, exit 3. Returns the process's exit code.
template <typename... InputErrors, typename Work>
int run(const char* program, Work&& work) {
  try {
    return exit_code(work());
  } catch (const std::invalid_argument& e) {
    std::fflush(stdout);
    std::cerr << program << ": " << e.what() << '\n';
    return exit_code(ExitStatus::bad_input);
  } catch (const std::bad_alloc&) {
    std::fflush(stdout);
    std::cerr << program << ": out of memory (exit status 12); a smaller structure, or a "
              << "--memory-limit where the command has one, turns this into 'undecided'\n";
    return exit_code(ExitStatus::out_of_memory);
  } catch (const std::ios_base::failure& e) {
    std::fflush(stdout);
    std::cerr << program << ": " << e.what() << '\n';
    return exit_code(ExitStatus::bad_input);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    if ((... || (dynamic_cast<const InputErrors*>(&e) != nullptr))) {
      std::cerr << e.what() << '\n';
      return exit_code(ExitStatus::bad_input);
    }
    std::cerr << program
              << ": internal error (a bug; please report it with the input): " << e.what() << '\n';
    return exit_code(ExitStatus::internal_error);
  }
}

// "NAME=VALUE" items of a repeated --set option as compiler parameters
// (CompileOptions::parameters; run_compiler refuses names the compiler does not know).
inline std::map<std::string, std::string, std::less<>> parse_parameters(
    const std::vector<std::string>& items) {
  std::map<std::string, std::string, std::less<>> parameters;
  for (const std::string& item : items) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0)
      throw std::invalid_argument("--set " + item + ": expected NAME=VALUE");
    parameters[item.substr(0, equals)] = item.substr(equals + 1);
  }
  return parameters;
}

}  // namespace termes::front_end
