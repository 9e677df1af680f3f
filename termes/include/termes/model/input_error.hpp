// Errors in files given by the user: always "FILE:LINE:COL: what was expected".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace termes {

class InputError : public std::runtime_error {
 public:
  // line and column count from 1; line 0 means "the file as a whole" (e.g. it cannot be read).
  InputError(std::string file, std::size_t line, std::size_t column, std::string message);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string message_;
};

// Line and column (from 1) of a byte offset in a text.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};
TextPosition position_of_offset(std::string_view text, std::size_t offset);

// Reads a whole file ("-" is standard input). Throws InputError if it cannot be read, or if it
// is a directory.
std::string read_text_file(const std::string& path);

// A piece of input as it may be shown in a message: at most `max_chars` characters (then
// "... (N bytes)"), control bytes and bytes >= 0x7f as \xNN, so that no message floods or
// reprograms a terminal.
std::string printable_excerpt(std::string_view text, std::size_t max_chars = 40);

}  // namespace termes
