// `termes-bench` as a researcher runs it: a tiny ladder end to end (CSV and summary), a run past
// the time limit, a crashing run, shards, the summary of existing CSVs, usage errors.
// Timeouts and crashes use the hidden --with-test-compilers (test-stall sleeps, test-crash
// aborts, test-memory exhausts a memory limit), so that these tests depend neither on how fast
// the real compilers are on this machine nor on which ones are registered.
#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "bfd/registry.hpp"
#include "support/run_program.hpp"

using termes::testing::run_program;
using termes::testing::slurp;
using termes::testing::temporary_directory;
using termes::testing::write_file;

namespace {

const std::string bench = TERMES_BINARY_DIR "/apps/termes-bench/termes-bench";
const std::string header =
    "compiler,family,size,locations,bricks,run,seed,status,seconds,peak_rss_kb";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The data rows of a CSV, each split into its fields; checks the header line.
std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  const auto all = lines(csv);
  REQUIRE_FALSE(all.empty());
  CHECK(all.front() == header);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 1; k < all.size(); ++k) rows.push_back(split(all[k], ','));
  return rows;
}

bool is_whole_number(const std::string& text) {
  return !text.empty() &&
         std::all_of(
             text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string first_registered_compiler() {
  return termes::builtin_compilers().compilers().front()->name();
}

}  // namespace

TEST_CASE("termes-bench: a tiny ladder of every registered compiler runs end to end", "[bench]") {
  const std::string dir = temporary_directory();
  const std::size_t compilers = termes::builtin_compilers().compilers().size();
  REQUIRE(compilers > 0);
  const auto run = run_program(bench +
                               " --compiler all --family flat,random-buildable --sizes 3,6"
                               " --runs 2 --time-limit 20 --fit-from 0 --csv " +
                               dir + "/runs.csv");
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.err.find('\r') == std::string::npos);  // no progress display when not a terminal

  const auto rows = csv_rows(slurp(dir + "/runs.csv"));
  REQUIRE(rows.size() == compilers * 2 * 2 * 2);
  std::set<std::string> names;
  for (const auto& row : rows) {
    INFO(fmt::format("{}", fmt::join(row, ",")));
    REQUIRE(row.size() == 10);
    names.insert(row[0]);
    CHECK((row[1] == "flat" || row[1] == "random-buildable"));
    CHECK((row[2] == "3" || row[2] == "6"));
    const std::uint64_t size = std::stoull(row[2]);
    CHECK(row[3] == std::to_string(size * size));   // every cell is a location
    if (row[1] == "flat") CHECK(row[4] == row[3]);  // height 1 everywhere
    CHECK((row[5] == "1" || row[5] == "2"));
    CHECK(row[6] == row[5]);                            // run k uses seed k (from --seed 1)
    CHECK((row[7] == "map" || row[7] == "undecided"));  // buildable: never unbuildable
    CHECK(std::stod(row[8]) >= 0);
    CHECK(std::stod(row[8]) < 20);
    CHECK(is_whole_number(row[9]));
    CHECK(std::stoull(row[9]) > 0);
  }
  CHECK(names.size() == compilers);

  // The summary (standard output, as the CSV went to a file): a header, a line per size, a
  // slope line per series.
  const auto summary = lines(run.out);
  REQUIRE(summary.size() == 1 + compilers * 2 * (2 + 1));
  CHECK_THAT(summary.front(), Catch::StartsWith("compiler"));
  for (const char* column : {"locations", "runs", "outcome", "mean_s", "min_s", "max_s", "peak_MB"})
    CHECK_THAT(summary.front(), Catch::Contains(column));
  CHECK_THAT(run.out, Catch::Contains(first_registered_compiler() + " flat: slope "));
  CHECK_THAT(run.out, Catch::Contains("over 2 sizes (9 to 36 locations"));
}

TEST_CASE(
    "termes-bench: without --csv the CSV is standard output and the summary goes to "
    "standard error",
    "[bench]") {
  const auto run =
      run_program(bench + " --compiler " + first_registered_compiler() + " --sizes 3 --runs 1");
  REQUIRE(run.status == 0);
  const auto rows = csv_rows(run.out);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][0] == first_registered_compiler());
  CHECK_THAT(run.err, Catch::StartsWith("compiler"));
}

TEST_CASE("termes-bench: a run past the time limit is recorded as timeout and ends its series",
          "[bench]") {
  const std::string dir = temporary_directory();
  const auto run = run_program(bench +
                               " --with-test-compilers --compiler test-stall --sizes 3,6"
                               " --runs 2 --time-limit 0.2 --csv " +
                               dir + "/runs.csv");
  REQUIRE(run.status == 0);
  const auto rows = csv_rows(slurp(dir + "/runs.csv"));
  REQUIRE(rows.size() == 1);  // run 2 of size 3 and all of size 6 are skipped
  CHECK(rows[0][0] == "test-stall");
  CHECK(rows[0][2] == "3");
  CHECK(rows[0][7] == "timeout");
  CHECK(std::stod(rows[0][8]) >= 0.2);
  CHECK(std::stod(rows[0][8]) < 5);
  CHECK_THAT(run.err, Catch::Contains("test-stall flat size 3 run 1: timeout; skipping run 2 of "
                                      "size 3 and size 6"));
  CHECK_THAT(run.out, Catch::Contains("1 timeout"));

  // --keep-going: every run is tried.
  const auto every = run_program(bench +
                                 " --with-test-compilers --compiler test-stall --sizes 3,6"
                                 " --runs 2 --time-limit 0.1 --keep-going");
  REQUIRE(every.status == 0);
  const auto all_rows = csv_rows(every.out);
  REQUIRE(all_rows.size() == 4);
  for (const auto& row : all_rows) CHECK(row[7] == "timeout");
  CHECK_THAT(every.err, Catch::Contains("test-stall flat size 6 run 2: timeout\n"));
}

TEST_CASE("termes-bench: a crashing run is recorded, noted, and the bench goes on", "[bench]") {
  const std::string dir = temporary_directory();
  const auto run =
      run_program(bench + " --with-test-compilers --compiler test-crash," +
                  first_registered_compiler() + " --sizes 3 --runs 1 --csv " + dir + "/runs.csv");
  CHECK(run.status == 1);  // some run crashed; all are recorded
  const auto rows = csv_rows(slurp(dir + "/runs.csv"));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0][0] == "test-crash");
  CHECK(rows[0][7] == "crash");
  CHECK(rows[1][0] == first_registered_compiler());
  CHECK(rows[1][7] == "map");
  CHECK_THAT(run.err, Catch::Contains("test-crash flat size 3 run 1: crash (killed by signal 6"));

  // Out of memory under --memory-limit (a separate invocation: the limit applies to every run).
  const auto hungry = run_program(bench +
                                  " --with-test-compilers --compiler test-memory"
                                  " --sizes 3 --runs 1 --memory-limit 256");
  CHECK(hungry.status == 1);
  const auto hungry_rows = csv_rows(hungry.out);
  REQUIRE(hungry_rows.size() == 1);
  CHECK(hungry_rows[0][7] == "crash");
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer reserves terabytes: a memory limit breaks it
  CHECK_THAT(hungry.err, Catch::Contains("test-memory flat size 3 run 1: crash (out of memory"));
#endif
}

TEST_CASE("termes-bench: the shards of an experiment together hold every series once", "[bench]") {
  const auto whole = run_program(bench + " --experiment fig4 --dry-run");
  REQUIRE(whole.status == 0);
  auto expected = lines(whole.out);
  REQUIRE(expected.size() == 1 + 4 * termes::builtin_compilers().compilers().size());
  CHECK_THAT(expected.front(), Catch::Contains("10 runs per size, time limit 300 s"));
  CHECK_THAT(whole.out, Catch::Contains("flat: 3 6 10 18 32 56 100 178 316 562 1000\n"));
  CHECK_THAT(whole.out, Catch::Contains("rafts: 6 10 18 32 56 100 178 316 562 1000\n"));
  expected.erase(expected.begin());
  std::vector<std::string> from_shards;
  for (int shard = 1; shard <= 3; ++shard) {
    const auto part =
        run_program(bench + " --experiment fig4 --dry-run --shard " + std::to_string(shard) + "/3");
    REQUIRE(part.status == 0);
    auto got = lines(part.out);
    got.erase(got.begin());
    from_shards.insert(from_shards.end(), got.begin(), got.end());
  }
  std::sort(expected.begin(), expected.end());
  std::sort(from_shards.begin(), from_shards.end());
  CHECK(from_shards == expected);

  const auto quick = run_program(bench + " --experiment fig4 --quick --dry-run");
  REQUIRE(quick.status == 0);
  CHECK_THAT(quick.out, Catch::Contains("3 runs per size, time limit 3 s"));
  CHECK_THAT(quick.out, Catch::Contains("flat: 3 6 10 18 32 56 100 178 316\n"));
}

TEST_CASE("termes-bench --summarize: concatenated CSVs, the slope of a known power law",
          "[bench]") {
  const std::string dir = temporary_directory();
  // seconds = 1e-9 * locations^2 at 100, 1024 and 10000 locations: slope exactly 2; the timeout
  // at 99856 locations is left out of the fit.
  write_file(dir + "/part1.csv", header +
                                     "\n"
                                     "bfd0,flat,10,100,100,1,1,map,1e-05,2000\n"
                                     "bfd0,flat,10,100,100,2,2,map,1e-05,2000\n"
                                     "bfd0,flat,32,1024,1024,1,1,map,0.001048576,2100\n");
  write_file(dir + "/part2.csv", header +
                                     "\n"
                                     "bfd0,flat,100,10000,10000,1,1,map,0.1,2200\n"
                                     "bfd0,flat,316,99856,99856,1,1,timeout,3.0,2300\n");
  const std::string parts = " " + dir + "/part1.csv " + dir + "/part2.csv";
  const auto run = run_program(bench + " --fit-from 100 --summarize" + parts);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("bfd0 flat: slope 2.00 of log10(seconds) against "
                                      "log10(locations) over 3 sizes (100 to 10000 locations, "
                                      "R^2 1.000)"));
  // By default the fit starts at 1000 locations.
  CHECK_THAT(run_program(bench + " --summarize" + parts).out,
             Catch::Contains("bfd0 flat: slope 2.00 of log10(seconds) against log10(locations) "
                             "over 2 sizes (1024 to 10000 locations"));
  CHECK_THAT(run.out, Catch::Contains("1 timeout"));
  CHECK_THAT(run.out, Catch::Contains("2 map"));

  write_file(dir + "/bad.csv", header + "\nbfd0,flat,10,100,100,1,1,finished,0.1,2000\n");
  const auto bad = run_program(bench + " --summarize " + dir + "/bad.csv");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::StartsWith(dir + "/bad.csv:2:26: expected a status"));
}

TEST_CASE("termes-bench: bad arguments exit 2 with a message", "[bench]") {
  const auto expect_refusal = [](const std::string& arguments, const std::string& message) {
    const auto run = run_program(bench + " " + arguments);
    INFO(arguments);
    CHECK(run.status == 2);
    CHECK_THAT(run.err, Catch::Contains(message));
    CHECK(run.out.find("compiler,family") == std::string::npos);  // nothing was run
  };
  const std::string compiler = " --compiler " + first_registered_compiler();
  expect_refusal("", "--compiler is required");
  expect_refusal("--compiler nonexistent", "unknown compiler 'nonexistent'");
  expect_refusal(compiler + " --family bogus", "unknown family 'bogus'");
  expect_refusal(compiler + " --sizes 3,x", "'x' is not a grid side");
  expect_refusal(compiler + " --sizes 0", "'0' is not a grid side");
  expect_refusal(compiler + " --sizes 316:10", "FROM <= TO");
  expect_refusal(compiler + " --family rafts --sizes 3", "rafts needs a size of at least 5");
  expect_refusal(compiler + " --sizes 70000", "at most 65536");
  expect_refusal(compiler + " --runs 0", "--runs");
  expect_refusal(compiler + " --time-limit -1", "--time-limit");
  expect_refusal(compiler + " --shard 3/2", "--shard 3/2: expected i/n with 1 <= i <= n");
  expect_refusal(compiler + " --shard half", "--shard half: expected i/n");
  expect_refusal(compiler + " --quick", "--quick needs --experiment fig4");
  expect_refusal("--experiment fig5", "--experiment");
  expect_refusal("--summarize /nonexistent.csv", "/nonexistent.csv: cannot open");
  expect_refusal(compiler + " --summarize /nonexistent.csv", "cannot be combined");
  expect_refusal(compiler + " --frobnicate", "--frobnicate");
}
