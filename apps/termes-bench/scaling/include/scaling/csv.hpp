// The CSV of termes-bench (docs/guide.md): a header line, then one row per run,
//   compiler,family,size,locations,bricks,run,seed,status,seconds,peak_rss_kb
// Files written by several shards concatenate: a reader skips every header line.
#pragma once

#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "scaling/run_record.hpp"

namespace termes::scaling {

inline constexpr std::string_view csv_header =
    "compiler,family,size,locations,bricks,run,seed,status,seconds,peak_rss_kb";

// One row, without the line break. Seconds with 7 significant digits.
std::string format_csv_row(const RunRecord& record);

// Every row of a CSV written by termes-bench; header lines (anywhere) and blank lines are
// skipped. Throws InputError(source_name, line, column, ...) for a malformed row.
std::vector<RunRecord> read_csv(std::istream& in, const std::string& source_name);

}  // namespace termes::scaling
