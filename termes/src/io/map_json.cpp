#include "termes/io/map_json.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "termes/model/input_error.hpp"

namespace termes {

namespace {

using Json = nlohmann::json;

// A character iterator that records the last position the JSON lexer read, so that every SAX
// event can be attributed to a line and column of the input (nlohmann's SAX events carry none).
class TrackedIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackedIterator() = default;
  TrackedIterator(const char* p, const char** last_read) : p_(p), last_read_(last_read) {}
  reference operator*() const {
    *last_read_ = p_;
    return *p_;
  }
  TrackedIterator& operator++() {
    ++p_;
    return *this;
  }
  TrackedIterator operator++(int) {
    TrackedIterator copy = *this;
    ++p_;
    return copy;
  }
  // C++20 derives != from ==.
  friend bool operator==(const TrackedIterator& a, const TrackedIterator& b) {
    return a.p_ == b.p_;
  }

 private:
  const char* p_ = nullptr;
  const char** last_read_ = nullptr;
};

// One directed edge as written in the file, with the offset of its opening bracket.
struct EdgeRecord {
  std::array<std::uint32_t, 4> cells;
  std::size_t offset;
};
struct ProbabilityRecord {
  std::array<std::uint32_t, 4> cells;
  double probability;
  std::size_t offset;
};

// What the SAX reader is inside of. The map schema is shallow, so a small enum and a depth
// counter describe every position of interest.
enum class Field { none, format, rows, cols, heights, start, exits, edges, probabilities, other };

class MapSaxReader : public nlohmann::json_sax<Json> {
 public:
  MapSaxReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  const char* last_read = nullptr;

  MapFile finish() {
    if (!format_seen_) fail_at(end_offset(), "expected the field \"format\": \"termes-map/1\"");
    if (!ready_) start_map();
    check_dimensions(ready_->structure.rows(), ready_->structure.cols());
    MapFile result = std::move(*ready_);
    for (const EdgeRecord& e : pending_edges_) apply_edge(result, e);
    if (!edges_seen_)
      fail_at(end_offset(), "expected the field \"edges\" (a list of [r1,c1,r2,c2])");
    for (const ProbabilityRecord& p : pending_probabilities_) apply_probability(result, p);
    return result;
  }

  // --- nlohmann::json_sax interface -------------------------------------------------------
  bool null() override { return scalar_value("null"); }
  bool boolean(bool) override { return scalar_value("a boolean"); }
  bool number_integer(number_integer_t v) override {
    if (v < 0) return number_value(-1.0, false);
    return number_value(static_cast<double>(v), true, static_cast<std::uint64_t>(v));
  }
  bool number_unsigned(number_unsigned_t v) override {
    return number_value(static_cast<double>(v), true, v);
  }
  bool number_float(number_float_t v, const string_t&) override { return number_value(v, false); }
  bool string(string_t& s) override {
    if (depth_ == 1 && field_ == Field::format) {
      if (s != "termes-map/1")
        fail(fmt::format("unknown format \"{}\"; expected \"termes-map/1\"", s));
      format_seen_ = true;
      return true;
    }
    return scalar_value("a string");
  }
  bool binary(binary_t&) override { return scalar_value("binary data"); }

  bool start_object(std::size_t) override {
    if (depth_ == 0) {
      depth_ = 1;
      return true;
    }
    if (field_ != Field::other) fail(fmt::format("expected {}, found an object", expected()));
    ++depth_;
    return true;
  }
  bool end_object() override {
    --depth_;
    return true;
  }
  bool key(string_t& k) override {
    if (depth_ != 1) return true;  // keys inside ignored extra fields
    field_ = field_of(k);
    if (field_ != Field::other) {
      const auto bit = 1u << static_cast<unsigned>(field_);
      if (seen_fields_ & bit) fail(fmt::format("the field \"{}\" is given twice", k));
      seen_fields_ |= bit;
    }
    return true;
  }
  bool start_array(std::size_t) override {
    if (depth_ == 0) fail("expected a JSON object { \"format\": \"termes-map/1\", ... }");
    if (field_ == Field::other) {
      ++depth_;
      return true;
    }
    ++depth_;
    const int inner = depth_ - 1;  // 1 = the field's own list, 2 = an element of it
    if (inner == 1) {
      if (!is_list_field(field_)) fail(fmt::format("expected {}, found a list", expected()));
      element_index_ = 0;
      if (field_ == Field::heights) heights_.clear();
      if (field_ == Field::start) tuple_.clear(), start_offset_ = offset();
      if (field_ == Field::edges) edges_seen_ = true;
      return true;
    }
    if (inner == 2 && field_ != Field::start) {
      tuple_.clear();
      tuple_offset_ = offset();
      if (field_ == Field::heights) row_begin_ = heights_.size();
      return true;
    }
    fail(fmt::format("expected {}, found a nested list", expected()));
  }
  bool end_array() override {
    const int inner = depth_ - 1;
    --depth_;
    if (field_ == Field::other) return true;
    if (inner == 1) {
      if (field_ == Field::start) finish_start();
      if (field_ == Field::heights) rows_in_heights_ = element_index_, heights_done_ = true;
      if (field_ == Field::exits) exits_done_ = true;
      return true;
    }
    if (inner == 2) finish_element();
    ++element_index_;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    const std::size_t cut = what.find(": ", what.find("column"));
    if (cut != std::string::npos) what = what.substr(cut + 2);
    fail_at(position == 0 ? 0 : position - 1, "malformed JSON: " + what);
  }

 private:
  static Field field_of(const std::string& k) {
    if (k == "format") return Field::format;
    if (k == "rows") return Field::rows;
    if (k == "cols") return Field::cols;
    if (k == "heights") return Field::heights;
    if (k == "start") return Field::start;
    if (k == "exits") return Field::exits;
    if (k == "edges") return Field::edges;
    if (k == "probabilities") return Field::probabilities;
    return Field::other;
  }
  static bool is_list_field(Field f) {
    return f == Field::heights || f == Field::start || f == Field::exits || f == Field::edges ||
           f == Field::probabilities;
  }
  std::string expected() const {
    switch (field_) {
      case Field::format:
        return "\"termes-map/1\"";
      case Field::rows:
        return "the number of rows (an integer >= 1)";
      case Field::cols:
        return "the number of columns (an integer >= 1)";
      case Field::heights:
        return "a list of rows, each a list of heights (integers >= 0)";
      case Field::start:
        return "the start cell [row, col]";
      case Field::exits:
        return "a list of exit cells [row, col]";
      case Field::edges:
        return "a list of edges [r1, c1, r2, c2]";
      case Field::probabilities:
        return "a list of [r1, c1, r2, c2, probability]";
      default:
        return "a value";
    }
  }

  std::size_t offset() const {
    return last_read ? static_cast<std::size_t>(last_read - text_.data()) : 0;
  }
  [[noreturn]] void fail_at(std::size_t at, const std::string& message) const {
    const TextPosition pos = position_of_offset(text_, at);
    throw InputError(file_, pos.line, pos.column, message);
  }
  // Where the value that the lexer just read begins. The lexer has read the whole token, and for
  // numbers one character more; step back over it. Brackets are exact already.
  std::size_t value_offset() const {
    std::size_t at = offset();
    if (at >= text_.size()) return text_.size();
    const auto token_char = [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '+' || ch == '-' || ch == '.';
    };
    const char ch = text_[at];
    if (ch == '[' || ch == '{') return at;
    if (ch == '"') {  // a string's closing quote: find the opening one
      while (at > 0) {
        --at;
        if (text_[at] == '"' && (at == 0 || text_[at - 1] != '\\')) return at;
      }
      return at;
    }
    if (!token_char(ch) && at > 0) --at;
    while (at > 0 && token_char(text_[at - 1])) --at;
    return at;
  }
  // The last character that is not white space: where "missing field" errors point.
  std::size_t end_offset() const {
    std::size_t at = text_.size();
    while (at > 0 && std::isspace(static_cast<unsigned char>(text_[at - 1]))) --at;
    return at == 0 ? 0 : at - 1;
  }
  [[noreturn]] void fail(const std::string& message) const { fail_at(value_offset(), message); }

  bool scalar_value(const char* what) {
    if (depth_ == 0) fail("expected a JSON object { \"format\": \"termes-map/1\", ... }");
    if (field_ == Field::other) return true;
    fail(fmt::format("expected {}, found {}", expected(), what));
  }

  bool number_value(double value, bool is_unsigned, std::uint64_t u = 0) {
    if (depth_ == 0) return scalar_value("a number");
    const int inner = depth_ - 1;
    switch (field_) {
      case Field::other:
        return true;
      case Field::rows:
      case Field::cols: {
        if (inner != 0 || !is_unsigned || u == 0 || u > 0xFFFFFFFFull)
          fail(fmt::format("expected {}", expected()));
        (field_ == Field::rows ? rows_ : cols_) = static_cast<std::uint32_t>(u);
        (field_ == Field::rows ? rows_offset_ : cols_offset_) = value_offset();
        return true;
      }
      case Field::heights: {
        if (inner != 2) fail(fmt::format("expected {}", expected()));
        if (!is_unsigned || u > max_height)
          fail(fmt::format("expected a height: an integer from 0 (no location) to {}", max_height));
        heights_.push_back(static_cast<Height>(u));
        return true;
      }
      case Field::start:
      case Field::exits:
      case Field::edges:
      case Field::probabilities: {
        const bool tuple_level = field_ == Field::start ? inner == 1 : inner == 2;
        if (!tuple_level) fail(fmt::format("expected {}", expected()));
        const bool is_probability_slot = field_ == Field::probabilities && tuple_.size() == 4;
        if (is_probability_slot) {
          if (!(value >= 0.0 && value <= 1.0) || std::isnan(value))
            fail("expected a probability between 0 and 1");
          probability_ = value;
          tuple_.push_back(0);
          return true;
        }
        if (!is_unsigned || u > 0xFFFFFFFFull)
          fail(fmt::format("expected a row or column number (an integer >= 0) in {}", expected()));
        tuple_.push_back(static_cast<std::uint32_t>(u));
        return true;
      }
      default:
        fail(fmt::format("expected {}, found a number", expected()));
    }
  }

  std::size_t tuple_length() const {
    switch (field_) {
      case Field::start:
      case Field::exits:
        return 2;
      case Field::edges:
        return 4;
      case Field::probabilities:
        return 5;
      default:
        return 0;
    }
  }

  void finish_start() {
    if (tuple_.size() != 2) fail("expected the start cell as [row, col]");
    start_ = Cell{tuple_[0], tuple_[1]};
  }

  void finish_element() {
    if (field_ == Field::heights) {
      const std::size_t length = heights_.size() - row_begin_;
      if (!structure_known_width_)
        width_of_heights_ = length;
      else if (length != width_of_heights_)
        fail_at(tuple_offset_, fmt::format("this row has {} heights, the first row has {}", length,
                                           width_of_heights_));
      structure_known_width_ = true;
      return;
    }
    if (tuple_.size() != tuple_length())
      fail_at(tuple_offset_,
              fmt::format("expected {} numbers in each element of {}", tuple_length(), expected()));
    if (field_ == Field::exits) exits_.push_back({Cell{tuple_[0], tuple_[1]}, tuple_offset_});
    if (field_ == Field::edges) {
      const EdgeRecord edge{{tuple_[0], tuple_[1], tuple_[2], tuple_[3]}, tuple_offset_};
      // Files written by termes give the structure first: then edges go straight into the map.
      if (!ready_ && structure_complete()) start_map();
      if (ready_)
        apply_edge(*ready_, edge);
      else
        pending_edges_.push_back(edge);
    }
    if (field_ == Field::probabilities)
      pending_probabilities_.push_back(
          {{tuple_[0], tuple_[1], tuple_[2], tuple_[3]}, probability_, tuple_offset_});
  }

  bool structure_complete() const { return heights_done_ && start_ && exits_done_; }
  void start_map() {
    Structure structure = build_structure();
    Map map(structure);
    ready_ = MapFile{std::move(structure), std::move(map)};
  }
  void check_dimensions(std::uint32_t rows, std::uint32_t cols) const {
    if (rows_ && *rows_ != rows)
      fail_at(rows_offset_,
              fmt::format("\"rows\" is {} but \"heights\" has {} rows", *rows_, rows));
    if (cols_ && *cols_ != cols)
      fail_at(cols_offset_,
              fmt::format("\"cols\" is {} but \"heights\" has {} columns", *cols_, cols));
  }

  Structure build_structure() {
    const std::size_t end = end_offset();
    if (!(seen_fields_ & (1u << static_cast<unsigned>(Field::heights))))
      fail_at(end, "expected the field \"heights\"");
    if (!start_) fail_at(end, "expected the field \"start\": [row, col]");
    if (exits_.empty()) fail_at(end, "expected the field \"exits\" with at least one exit");
    const std::uint32_t rows = static_cast<std::uint32_t>(rows_in_heights_);
    const std::uint32_t cols = static_cast<std::uint32_t>(width_of_heights_);
    check_dimensions(rows, cols);
    if (rows == 0 || cols == 0) fail_at(end, "\"heights\" must have at least one row and column");
    Structure s(rows, cols);
    for (Index i = 0; i < heights_.size(); ++i) s.set_height(i, heights_[i]);
    const auto location = [&](Cell c, std::size_t at, const char* what) {
      if (!s.in_grid(c.row, c.col) || !s.is_location(s.index(c)))
        fail_at(at,
                fmt::format("the {} {} is not a location of the structure", what, format_cell(c)));
      return s.index(c);
    };
    s.set_start(location(*start_, start_offset_, "start"));
    for (const auto& [cell, at] : exits_) {
      const Index e = location(cell, at, "exit");
      if (s.is_start(e))
        fail_at(at, fmt::format("the exit {} is also the start", format_cell(cell)));
      s.add_exit(e);
    }
    return s;
  }

  // Both endpoints must be 4-adjacent locations; returns their indices.
  std::pair<Index, Index> edge_cells(const Structure& s, const std::array<std::uint32_t, 4>& t,
                                     std::size_t at) const {
    const Cell a{t[0], t[1]}, b{t[2], t[3]};
    for (const Cell c : {a, b})
      if (!s.in_grid(c.row, c.col) || !s.is_location(s.index(c)))
        fail_at(at, fmt::format("edge [{},{},{},{}]: {} is not a location of the structure", t[0],
                                t[1], t[2], t[3], format_cell(c)));
    const std::uint32_t dr = a.row > b.row ? a.row - b.row : b.row - a.row;
    const std::uint32_t dc = a.col > b.col ? a.col - b.col : b.col - a.col;
    if (dr + dc != 1)
      fail_at(at, fmt::format("edge [{},{},{},{}]: {} and {} are not 4-adjacent", t[0], t[1], t[2],
                              t[3], format_cell(a), format_cell(b)));
    return {s.index(a), s.index(b)};
  }

  void apply_edge(MapFile& file, const EdgeRecord& e) const {
    const auto [from, to] = edge_cells(file.structure, e.cells, e.offset);
    file.map.set_edge(from, to);
  }

  void apply_probability(MapFile& file, const ProbabilityRecord& p) const {
    const auto [from, to] = edge_cells(file.structure, p.cells, p.offset);
    if (!file.map.points(from, to))
      fail_at(p.offset,
              fmt::format("probability for {} -> {}, but the map has no such edge",
                          format_cell(file.structure, from), format_cell(file.structure, to)));
    file.map.set_probability(from, to, p.probability);
  }

  std::string_view text_;
  const std::string& file_;
  int depth_ = 0;
  Field field_ = Field::none;
  unsigned seen_fields_ = 0;
  bool format_seen_ = false;
  bool edges_seen_ = false;
  std::size_t element_index_ = 0;
  std::vector<std::uint32_t> tuple_;
  std::size_t tuple_offset_ = 0;
  double probability_ = 0;

  std::optional<std::uint32_t> rows_, cols_;
  std::size_t rows_offset_ = 0, cols_offset_ = 0;
  std::vector<Height> heights_;
  std::size_t row_begin_ = 0;
  std::size_t rows_in_heights_ = 0;
  std::size_t width_of_heights_ = 0;
  bool structure_known_width_ = false;
  std::optional<Cell> start_;
  std::size_t start_offset_ = 0;
  std::vector<std::pair<Cell, std::size_t>> exits_;
  bool heights_done_ = false, exits_done_ = false;
  std::optional<MapFile> ready_;  // the map being filled, once the structure is known
  std::vector<EdgeRecord> pending_edges_;
  std::vector<ProbabilityRecord> pending_probabilities_;
};

}  // namespace

MapFile parse_map_json(std::string_view text, const std::string& file_name) {
  MapSaxReader reader(text, file_name);
  TrackedIterator first(text.data(), &reader.last_read);
  TrackedIterator last(text.data() + text.size(), &reader.last_read);
  Json::sax_parse(first, last, &reader);
  return reader.finish();
}

MapFile read_map_file(const std::string& path) {
  return parse_map_json(read_text_file(path), path == "-" ? std::string("<stdin>") : path);
}

void require_same_structure(const MapFile& file, const Structure& expected,
                            const std::string& name) {
  const Structure& got = file.structure;
  const auto mismatch = [&](const std::string& what) {
    throw InputError(name, 1, 1, "the map was made for a different structure: " + what);
  };
  if (got.rows() != expected.rows() || got.cols() != expected.cols())
    mismatch(fmt::format("it has {} x {} cells, the structure {} x {}", got.rows(), got.cols(),
                         expected.rows(), expected.cols()));
  for (Index i = 0; i < got.cell_count(); ++i)
    if (got.height(i) != expected.height(i))
      mismatch(fmt::format("the height at {} is {} in the map, {} in the structure",
                           format_cell(got, i), got.height(i), expected.height(i)));
  if (got.start() != expected.start())
    mismatch(fmt::format("its start is {}, the structure's {}", format_cell(got, got.start()),
                         format_cell(expected, expected.start())));
  if (got.exits() != expected.exits()) mismatch("its exits differ from the structure's");
}

namespace {

// Writes the map in chunks of about 64 KiB to `emit`, so that neither a file nor a string sink
// needs the whole text twice.
void emit_map_json(const Structure& s, const Map& map, const nlohmann::json& extra,
                   const std::function<void(std::string_view)>& emit) {
  fmt::memory_buffer buf;
  const auto flush = [&] {
    emit(std::string_view(buf.data(), buf.size()));
    buf.clear();
  };
  const auto cell = [&](Index i) { return s.cell(i); };
  fmt::format_to(
      std::back_inserter(buf),
      "{{ \"format\": \"termes-map/1\",\n  \"rows\": {}, \"cols\": {},\n  \"heights\": [", s.rows(),
      s.cols());
  for (std::uint32_t r = 0; r < s.rows(); ++r) {
    buf.append(std::string_view(r == 0 ? "[" : ",\n    ["));
    for (std::uint32_t c = 0; c < s.cols(); ++c) {
      if (c > 0) buf.push_back(',');
      fmt::format_to(std::back_inserter(buf), "{}", s.height(s.index(r, c)));
    }
    buf.push_back(']');
    if (buf.size() > (1u << 16)) flush();
  }
  const Cell st = cell(s.start());
  fmt::format_to(std::back_inserter(buf), "],\n  \"start\": [{},{}], \"exits\": [", st.row, st.col);
  bool first = true;
  for (const Index e : s.exits()) {
    const Cell c = cell(e);
    fmt::format_to(std::back_inserter(buf), "{}[{},{}]", first ? "" : ",", c.row, c.col);
    first = false;
  }
  buf.append(std::string_view("],\n  \"edges\": ["));
  first = true;
  const auto append_number = [&](std::uint32_t value) {
    const fmt::format_int digits(value);
    buf.append(digits.data(), digits.data() + digits.size());
  };
  const auto write_edge = [&](Index from, Index to, std::optional<double> probability) {
    const Cell a = cell(from), b = cell(to);
    buf.append(std::string_view(first ? "\n    [" : ",\n    ["));
    append_number(a.row);
    buf.push_back(',');
    append_number(a.col);
    buf.push_back(',');
    append_number(b.row);
    buf.push_back(',');
    append_number(b.col);
    if (probability) fmt::format_to(std::back_inserter(buf), ",{}", *probability);
    buf.push_back(']');
    first = false;
    if (buf.size() > (1u << 16)) flush();
  };
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    const bool ab = map.points(a, b), ba = map.points(b, a);
    const bool conflicting = map.is_conflicting(a, b);
    if (ab || conflicting) write_edge(a, b, std::nullopt);
    if (ba || conflicting) write_edge(b, a, std::nullopt);
  });
  buf.append(std::string_view("]"));
  if (map.has_probabilities()) {
    buf.append(std::string_view(",\n  \"probabilities\": ["));
    first = true;
    // Every probability that was given, steep edges included, so that a file read and written
    // again says the same (check_probabilities judges them, not the writer).
    for_each_adjacent_pair(s, [&](Index a, Index b) {
      if (map.has_probability(a, b)) write_edge(a, b, map.probability(a, b));
      if (map.has_probability(b, a)) write_edge(b, a, map.probability(b, a));
    });
    buf.append(std::string_view("]"));
  }
  for (const auto& [key, value] : extra.items()) {
    if (key == "format" || key == "rows" || key == "cols" || key == "heights" || key == "start" ||
        key == "exits" || key == "edges" || key == "probabilities")
      continue;
    fmt::format_to(std::back_inserter(buf), ",\n  {}: {}", Json(key).dump(), value.dump());
  }
  buf.append(std::string_view(" }\n"));
  flush();
}

}  // namespace

void write_map_json(std::ostream& out, const Structure& s, const Map& map,
                    const nlohmann::json& extra) {
  emit_map_json(
      s, map, extra,
      [&](std::string_view chunk) {
        out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      });
}

std::string format_map_json(const Structure& s, const Map& map, const nlohmann::json& extra) {
  std::string text;
  // About 24 bytes per edge and 3 per height: growing the string instead costs page faults
  // and copies that dominate the time on large maps.
  text.reserve(s.cell_count() * (2 * 24 + 3) + 1024);
  emit_map_json(s, map, extra, [&](std::string_view chunk) { text.append(chunk); });
  return text;
}

void write_map_json(std::ostream& out, const Structure& s, const Map& map) {
  write_map_json(out, s, map, nlohmann::json::object());
}

std::string format_map_json(const Structure& s, const Map& map) {
  return format_map_json(s, map, nlohmann::json::object());
}

}  // namespace termes
