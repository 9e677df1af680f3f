#include "termes/io/structure_format.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "termes/model/input_error.hpp"

namespace termes {

namespace {

constexpr std::uint64_t max_cells = 0xFFFFFFFFull;  // cell indices are 32-bit

bool is_separator(char ch) { return ch == ' ' || ch == '\t' || ch == ',' || ch == '\r'; }

struct Token {
  Height height = 0;
  Role role = Role::none;
};

class StructureParser {
 public:
  StructureParser(std::string_view text, const std::string& file,
                  const StructureReadOptions& options)
      : text_(text), file_(file), options_(options) {
    // Some editors start UTF-8 files with a byte order mark; it is not part of the grid, and
    // editors do not show it, so columns are counted after it.
    constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
    if (text_.substr(0, byte_order_mark.size()) == byte_order_mark)
      text_.remove_prefix(byte_order_mark.size());
  }

  Structure parse() {
    std::size_t line_number = 0;
    std::size_t begin = 0;
    // A final line break ends the last line; it does not start another one.
    while (begin < text_.size() || (begin == 0 && text_.empty())) {
      std::size_t end = text_.find('\n', begin);
      if (end == std::string_view::npos) end = text_.size();
      ++line_number;
      parse_line(text_.substr(begin, end - begin), line_number);
      if (end == text_.size()) break;
      begin = end + 1;
    }
    last_line_ = line_number;
    return build();
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw InputError(file_, line, column, message);
  }

  void parse_line(std::string_view line, std::size_t line_number) {
    const std::size_t first = line.find_first_not_of(" \t\r,");
    if (first == std::string_view::npos) return;  // blank line
    if (line[first] == '#') return;               // comment line
    const std::size_t row_begin = heights_.size();
    std::size_t pos = first;
    while (pos < line.size()) {
      if (is_separator(line[pos])) {
        ++pos;
        continue;
      }
      std::size_t end = pos;
      while (end < line.size() && !is_separator(line[end])) ++end;
      const Token token = parse_token(line.substr(pos, end - pos), line_number, pos + 1);
      record_role(token.role, line_number, pos + 1);
      heights_.push_back(token.height);
      pos = end;
    }
    const std::size_t row_length = heights_.size() - row_begin;
    row_begins_.push_back(row_begin);
    row_lines_.push_back(line_number);
    cols_ = std::max(cols_, row_length);
    const std::uint64_t cells = static_cast<std::uint64_t>(row_begins_.size()) * cols_;
    if (cells > max_cells)
      fail(line_number, 1,
           fmt::format("the grid would have {} rows x {} columns; at most {} cells are supported",
                       row_begins_.size(), cols_, max_cells));
    if (cells > options_.max_cells)
      fail(line_number, 1,
           fmt::format("the grid would have {} rows x {} columns = {} cells, more than the limit "
                       "of {} (--max-locations raises it)",
                       row_begins_.size(), cols_, cells, options_.max_cells));
  }

  Token parse_token(std::string_view token, std::size_t line, std::size_t column) const {
    const auto expected = [&] {
      fail(line, column,
           fmt::format("expected a height (an integer from 1 to {}) optionally followed by S "
                       "(start) or E (exit), or '.' or '0' for no location; found '{}'",
                       max_height, printable_excerpt(token)));
    };
    if (token == ".") return {};
    std::size_t digits = 0;
    while (digits < token.size() && token[digits] >= '0' && token[digits] <= '9') ++digits;
    if (digits == 0 || token.size() > digits + 1) expected();
    Token result;
    if (token.size() == digits + 1) {
      const char marker = token[digits];
      if (marker == 'S' || marker == 's')
        result.role = Role::start;
      else if (marker == 'E' || marker == 'e')
        result.role = Role::exit;
      else
        expected();
    }
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < digits; ++i) {
      value = value * 10 + static_cast<std::uint64_t>(token[i] - '0');
      if (value > max_height)
        fail(line, column,
             fmt::format("height {} is too large; heights go up to {}",
                         printable_excerpt(token.substr(0, digits)), max_height));
    }
    if (value == 0 && result.role != Role::none)
      fail(line, column,
           fmt::format("'{}': a {} must be a location with a height of at least 1",
                       printable_excerpt(token), result.role == Role::start ? "start" : "exit"));
    result.height = static_cast<Height>(value);
    return result;
  }

  void record_role(Role role, std::size_t line, std::size_t column) {
    const std::size_t index_in_rows = heights_.size();
    if (role == Role::start) {
      if (start_)
        fail(line, column,
             fmt::format("a second start; the structure has exactly one start and the first is "
                         "at line {}, column {}",
                         start_line_, start_column_));
      start_ = index_in_rows;
      start_line_ = line;
      start_column_ = column;
    } else if (role == Role::exit) {
      exits_.push_back(index_in_rows);
    }
  }

  // Converts a position in heights_ (rows of varying length) to the padded grid index.
  Index grid_index(std::size_t flat) const {
    const auto row_it = std::upper_bound(row_begins_.begin(), row_begins_.end(), flat) - 1;
    const std::size_t row = static_cast<std::size_t>(row_it - row_begins_.begin());
    return static_cast<Index>(row * cols_ + (flat - *row_it));
  }

  Structure build() const {
    const std::size_t end_line = last_line_ == 0 ? 1 : last_line_;
    if (row_begins_.empty() || cols_ == 0) fail(end_line, 1, "expected at least one grid row");
    Structure structure(static_cast<std::uint32_t>(row_begins_.size()),
                        static_cast<std::uint32_t>(cols_));
    std::size_t short_rows = 0;
    for (std::size_t r = 0; r < row_begins_.size(); ++r) {
      const std::size_t begin = row_begins_[r];
      const std::size_t end = r + 1 < row_begins_.size() ? row_begins_[r + 1] : heights_.size();
      if (end - begin < cols_ && options_.warnings != nullptr && ++short_rows <= 10)
        options_.warnings->push_back(
            fmt::format("{}:{}: row {} has {} of {} columns; padded with holes", file_,
                        row_lines_[r], r + 1, end - begin, cols_));
      for (std::size_t k = begin; k < end; ++k)
        structure.set_height(static_cast<Index>(r * cols_ + (k - begin)), heights_[k]);
    }
    if (short_rows > 10 && options_.warnings != nullptr)
      options_.warnings->push_back(
          fmt::format("{}: {} more short rows padded with holes", file_, short_rows - 10));
    if (!start_) fail(end_line, 1, "expected a start: mark exactly one location with S, e.g. '1S'");
    if (exits_.empty())
      fail(end_line, 1, "expected an exit: mark at least one location with E, e.g. '1E'");
    structure.set_start(grid_index(*start_));
    for (const std::size_t e : exits_) structure.add_exit(grid_index(e));
    return structure;
  }

  std::string_view text_;
  const std::string& file_;
  std::vector<Height> heights_;  // all tokens, row after row
  const StructureReadOptions& options_;
  std::vector<std::size_t> row_begins_;  // where each row starts in heights_
  std::vector<std::size_t> row_lines_;   // the line of each row
  std::size_t cols_ = 0;
  std::optional<std::size_t> start_;
  std::size_t start_line_ = 0, start_column_ = 0;
  std::vector<std::size_t> exits_;
  std::size_t last_line_ = 0;
};

}  // namespace

Structure parse_structure(std::string_view text, const std::string& file_name,
                          const StructureReadOptions& options) {
  return StructureParser(text, file_name, options).parse();
}

Structure read_structure_file(const std::string& path, const StructureReadOptions& options) {
  return parse_structure(read_text_file(path), path == "-" ? std::string("<stdin>") : path,
                         options);
}

std::string format_structure(const Structure& s) {
  const auto token = [&](Index i) -> std::string {
    if (!s.is_location(i)) return ".";
    const char* marker = s.is_start(i) ? "S" : s.is_exit(i) ? "E" : "";
    return fmt::format("{}{}", s.height(i), marker);
  };
  std::size_t width = 1;
  for (Index i = 0; i < s.cell_count(); ++i) width = std::max(width, token(i).size());
  std::string out;
  for (std::uint32_t r = 0; r < s.rows(); ++r) {
    std::string line;
    for (std::uint32_t c = 0; c < s.cols(); ++c) {
      if (c > 0) line += ' ';
      line += fmt::format("{:<{}}", token(s.index(r, c)), width);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace termes
