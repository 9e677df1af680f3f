#include "scaling/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "termes/generators/generators.hpp"
#include "termes/model/input_error.hpp"

namespace termes::scaling {

std::string format_csv_row(const RunRecord& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{:.7g},{}", r.compiler, r.family, r.size, r.locations,
                     r.bricks, r.run, r.seed, to_string(r.status), r.seconds, r.peak_rss_kb);
}

namespace {

// Reads the fields of one row, reporting errors at their column.
class RowReader {
 public:
  RowReader(std::string_view line, const std::string& source, std::size_t line_number)
      : line_(line), source_(source), line_number_(line_number) {}

  std::string_view next(std::string_view what) {
    if (position_ > line_.size()) fail(what, "the row ends early");
    const std::size_t comma = std::min(line_.find(',', position_), line_.size());
    field_start_ = position_;
    const std::string_view field = line_.substr(position_, comma - position_);
    position_ = comma + 1;
    return field;
  }

  template <typename Unsigned>
  Unsigned next_unsigned(std::string_view what) {
    const std::string_view field = next(what);
    Unsigned value{};
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc{} || end != field.data() + field.size())
      fail(what, fmt::format("'{}' is not a whole number", field));
    return value;
  }

  double next_seconds() {
    const std::string field(next("seconds"));
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(value) || value < 0)
      fail("seconds", fmt::format("'{}' is not a non-negative number", field));
    return value;
  }

  void expect_end() {
    if (position_ <= line_.size()) {
      field_start_ = position_ - 1;
      fail("the end of the row", "there are more than 10 fields");
    }
  }

  [[noreturn]] void fail(std::string_view what, const std::string& problem) const {
    throw InputError(source_, line_number_, field_start_ + 1,
                     fmt::format("expected {} ({}); rows are {}", what, problem, csv_header));
  }

 private:
  std::string_view line_;
  const std::string& source_;
  std::size_t line_number_;
  std::size_t position_ = 0;
  std::size_t field_start_ = 0;
};

}  // namespace

std::vector<RunRecord> read_csv(std::istream& in, const std::string& source_name) {
  std::vector<RunRecord> records;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line == csv_header) continue;
    RowReader row(line, source_name, line_number);
    RunRecord r;
    r.compiler = row.next("a compiler name");
    if (r.compiler.empty()) row.fail("a compiler name", "the field is empty");
    r.family = row.next("a family name");
    if (!family_from_string(r.family))
      row.fail("a family name", "unknown family '" + r.family + "'");
    r.size = row.next_unsigned<std::uint32_t>("the size");
    r.locations = row.next_unsigned<std::uint64_t>("the number of locations");
    r.bricks = row.next_unsigned<std::uint64_t>("the number of bricks");
    r.run = row.next_unsigned<std::uint32_t>("the run number");
    r.seed = row.next_unsigned<std::uint64_t>("the seed");
    const std::string_view status = row.next("a status");
    const auto parsed = run_status_from_string(status);
    if (!parsed)
      row.fail("a status",
               fmt::format("'{}' is none of map, unbuildable, undecided, timeout, crash", status));
    r.status = *parsed;
    r.seconds = row.next_seconds();
    r.peak_rss_kb = row.next_unsigned<std::uint64_t>("the peak memory in KiB");
    row.expect_end();
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace termes::scaling
