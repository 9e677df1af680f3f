// `termes repair` and `termes render --changes-from` as a user runs them: exit statuses, the list
// of changes, the written files (checked by exact and the validator), and bad --keep values.
#include <catch2/catch.hpp>

#include <fstream>

#include "bfd/registry.hpp"
#include "support/run_program.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using termes::testing::run_program;
using termes::testing::slurp;
using termes::testing::temporary_directory;
using termes::testing::termes_cli;
using termes::testing::write_file;

namespace {
// A centre tower two bricks above level ground: one change (the centre) repairs it.
const char* tower = "1S 1 1\n1 3 1\n1 1 1E\n";
}  // namespace

TEST_CASE("termes repair: writes the repaired structure and its map, lists the change", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/s.txt", tower);
  const auto run = run_program(termes_cli + " repair " + dir + "/s.txt --output " + dir +
                               "/r.txt --map " + dir + "/r.json");
  CHECK(run.status == 0);
  CHECK_THAT(run.err, Catch::Contains("1 change"));
  CHECK_THAT(run.err, Catch::Contains("(1,1): 3 -> "));
  const termes::Structure repaired = termes::read_structure_file(dir + "/r.txt");
  const termes::MapFile map = termes::read_map_file(dir + "/r.json");
  termes::require_same_structure(map, repaired, dir + "/r.json");
  CHECK(termes::validate_map(repaired, map.map).valid());
  CHECK(termes::run_compiler(*termes::builtin_compilers().find("exact"), repaired).status ==
        termes::CompileStatus::map);

  // The picture marks the changed location and names the change.
  const auto ascii =
      run_program(termes_cli + " render " + dir + "/r.txt --changes-from " + dir + "/s.txt");
  CHECK(ascii.status == 0);
  CHECK_THAT(ascii.out, Catch::StartsWith("1 change from"));
  CHECK_THAT(ascii.out, Catch::Contains("*"));
  const auto svg = run_program(termes_cli + " render " + dir +
                               "/r.txt --format svg --changes-from " + dir + "/s.txt");
  CHECK(svg.status == 0);
  CHECK_THAT(svg.out, Catch::Contains("locations changed from"));
  // The isometric view outlines the changed location (1,1) in orange, and only it.
  const auto iso = run_program(termes_cli + " render " + dir +
                               "/r.txt --format iso --changes-from " + dir + "/s.txt");
  CHECK(iso.status == 0);
  CHECK_THAT(iso.out, Catch::Contains("orange outline: locations changed from"));
  const std::size_t changed_cell = iso.out.find("data-cell=\"1,1\"");
  REQUIRE(changed_cell != std::string::npos);
  const std::size_t orange = iso.out.find("stroke=\"#e67e22\"");
  CHECK(orange > changed_cell);
  CHECK(orange < iso.out.find("data-cell=", changed_cell + 1));
  CHECK(iso.out.find("stroke=\"#e67e22\"", orange + 1) == std::string::npos);
  write_file(dir + "/other.txt", "1S 1E\n");
  CHECK(run_program(termes_cli + " render " + dir + "/r.txt --changes-from " + dir + "/other.txt")
            .status == 2);
}

TEST_CASE("termes repair --allow-remove: a removal is one change, listed as -> 0", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/s.txt", tower);
  const auto raised = run_program(termes_cli + " repair " + dir + "/s.txt --changes raise");
  CHECK(raised.status == 0);
  CHECK_THAT(raised.err, Catch::Contains("2 changes"));
  const auto run =
      run_program(termes_cli + " repair " + dir + "/s.txt --changes raise --allow-remove" +
                  " --output " + dir + "/r.txt --map " + dir + "/r.json");
  CHECK(run.status == 0);
  CHECK_THAT(run.err, Catch::Contains("1 change"));
  CHECK_THAT(run.err, Catch::Contains("(1,1): 3 -> 0"));
  const termes::Structure repaired = termes::read_structure_file(dir + "/r.txt");
  CHECK_FALSE(repaired.is_location(repaired.index(1, 1)));
  const termes::MapFile map = termes::read_map_file(dir + "/r.json");
  CHECK(termes::validate_map(repaired, map.map).valid());
}

TEST_CASE("termes repair: buildable input, none within K, and --help", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/flat.txt", "1S 1 1\n1 1 1\n1 1 1E\n");
  const auto unchanged = run_program(termes_cli + " repair " + dir + "/flat.txt");
  CHECK(unchanged.status == 0);
  CHECK_THAT(unchanged.err, Catch::Contains("nothing changed"));
  CHECK(termes::parse_structure(unchanged.out, "out") ==
        termes::read_structure_file(dir + "/flat.txt"));

  write_file(dir + "/s.txt", tower);
  const auto none =
      run_program(termes_cli + " repair " + dir + "/s.txt --max-changes 1 --keep 1,1");
  CHECK(none.status == 10);
  CHECK(none.out.empty());
  const auto kept = run_program(termes_cli + " repair " + dir + "/s.txt --keep '(1,1)'");
  CHECK(kept.status == 0);
  CHECK_THAT(kept.err, Catch::Contains("2 changes"));

  const auto help = run_program(termes_cli + " repair --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("Exit status"));
}

TEST_CASE("termes repair: bad input exits 2 with a clear message", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/s.txt", tower);
  const auto letters = run_program(termes_cli + " repair " + dir + "/s.txt --keep '(1,x)'");
  CHECK(letters.status == 2);
  CHECK_THAT(letters.err, Catch::Contains("expected the column number"));
  const auto outside = run_program(termes_cli + " repair " + dir + "/s.txt --keep 7,0");
  CHECK(outside.status == 2);
  CHECK_THAT(outside.err, Catch::Contains("outside the grid"));
  const auto missing = run_program(termes_cli + " repair " + dir + "/missing.txt");
  CHECK(missing.status == 2);
  CHECK(run_program(termes_cli + " repair " + dir + "/s.txt --changes sideways").status == 2);
  write_file(dir + "/bad.txt", "1S 1 x\n");
  const auto malformed = run_program(termes_cli + " repair " + dir + "/bad.txt");
  CHECK(malformed.status == 2);
  CHECK_THAT(malformed.err, Catch::Contains("bad.txt:1:"));
}

TEST_CASE("termes repair: the time limit is honoured", "[cli]") {
  const std::string dir = temporary_directory();
  const auto terrain =
      run_program(termes_cli + " generate terrain --size 150 --holes 0.1 --seed 2");
  REQUIRE(terrain.status == 0);
  write_file(dir + "/t.txt", terrain.out);
  const auto begin = std::chrono::steady_clock::now();
  const auto run = run_program(termes_cli + " repair " + dir + "/t.txt --time-limit 1");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  CHECK((run.status == 0 || run.status == 11));
#ifndef __SANITIZE_ADDRESS__  // sanitized code runs several times slower than the limit's checks assume
  CHECK(seconds < 1 + 0.2 + 0.2);  // the limit, its 0.2 s tolerance, starting the process
#else
  CHECK(seconds > 0);
#endif
}
