// Shared by the libFuzzer harnesses of this folder: how a harness reports a finding, and the
// check that an InputError points into the text it was raised for.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "termes/model/input_error.hpp"

namespace termes::fuzz {

// A finding: say what went wrong, then stop the process so that libFuzzer saves the input.
[[noreturn]] inline void finding(std::string_view what) {
  std::fprintf(stderr, "FUZZ FINDING: %.*s\n", static_cast<int>(what.size()), what.data());
  std::fflush(stderr);
  __builtin_trap();
}

inline void require(bool condition, std::string_view what) {
  if (!condition) finding(what);
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// An InputError is the expected rejection of malformed input, but it must name the file it was
// given and a line and column inside the text (1-based; one past the end of a line is allowed,
// e.g. for "expected more here").
inline void require_position_in_text(const InputError& error, std::string_view text,
                                     std::string_view file_name) {
  require(error.file() == file_name, "InputError names another file");
  require(error.line() >= 1 && error.column() >= 1, "InputError without LINE:COL");
  std::size_t line = 1, begin = 0;
  while (line < error.line()) {
    const std::size_t newline = text.find('\n', begin);
    require(newline != std::string_view::npos, "InputError names a line after the last one");
    begin = newline + 1;
    ++line;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string_view::npos) end = text.size();
  require(error.column() <= end - begin + 1, "InputError names a column after the end of its line");
  const std::string_view what = error.what();
  require(what.substr(0, file_name.size()) == file_name,
          "InputError message does not start with FILE");
}

}  // namespace termes::fuzz
