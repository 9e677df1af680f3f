// What every command-line front end does the same way: parse with CLI11, and turn errors into
// the exit statuses of CONTRACTS.md section 4 with a message on standard error. Header-only, for
// the programs in apps/ (libraries never print or exit).
#pragma once

#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace termes::front_end {

inline constexpr int exit_internal_error = 1;
inline constexpr int exit_bad_input = 2;

// Parses the command line. Returns nothing to go on, or the exit status: 0 after --help or
// --version (printed), 2 for a usage error (explained).
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_bad_input;
  }
  return std::nullopt;
}

// Runs the program's work and maps what escapes it: bad input (std::invalid_argument, or any
// exception whose what() already says "FILE:LINE:COL: ...", e.g. termes::InputError, which the
// caller lists in `InputErrors`) exits 2; everything else is an internal error, exit 1.
template <typename... InputErrors, typename Work>
int run(const char* program, Work&& work) {
  try {
    return work();
  } catch (const std::invalid_argument& e) {
    std::fflush(stdout);
    std::cerr << program << ": " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": out of memory\n";
    return exit_internal_error;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    if ((... || (dynamic_cast<const InputErrors*>(&e) != nullptr))) {
      std::cerr << e.what() << '\n';
      return exit_bad_input;
    }
    std::cerr << program << ": internal error: " << e.what() << '\n';
    return exit_internal_error;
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
