// What designers bring, as a user runs it: several exits and a start anywhere on the border
// (generate --exits --start), castles with moats, an unbuildable verdict with its explanation
// timed apart and a repair suggested, and repair --allow-add bridging a moat.
#include <catch2/catch.hpp>

#include "bfd/registry.hpp"
#include "support/run_program.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using termes::testing::run_program;
using termes::testing::temporary_directory;
using termes::testing::termes_cli;
using termes::testing::write_file;

namespace {
// A keep in a moat whose ring cannot be built, mended by a location in the moat.
const std::string moat = TERMES_SOURCE_DIR "/docs/examples/moat.txt";
}  // namespace

TEST_CASE("termes generate: --exits and --start for every family, and castles", "[cli]") {
  const std::string dir = temporary_directory();
  for (const char* family :
       {"flat", "random-buildable", "random-unbuildable", "terrain", "castle"}) {
    const auto run =
        run_program(termes_cli + " generate " + family + " --size 16 --exits 3 --start border " +
                    "--seed 2 --output " + dir + "/g.txt");
    INFO(family << ": " << run.err);
    REQUIRE(run.status == 0);
    const termes::Structure s = termes::read_structure_file(dir + "/g.txt");
    CHECK(s.exits().size() == 3);
    const termes::Cell start = s.cell(s.start());
    CHECK((start.row == 0 || start.col == 0 || start.row == 15 || start.col == 15));
    for (const termes::Index e : s.exits()) CHECK_FALSE(s.between_two_neighbours(e));
  }
  // A family without room for that many exits says how many it has and why.
  const auto refused = run_program(termes_cli + " generate flat --size 8 --exits 4");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.err, Catch::Contains("at most 3 exits") && Catch::Contains("corners"));
  CHECK(run_program(termes_cli + " generate castle --size 20 --bridges 4").status == 2);
  CHECK(run_program(termes_cli + " generate terrain --size 20 --start middle").status == 2);
}

TEST_CASE("termes compile: a ring explained at once, and the repair that bridges it suggested",
          "[cli]") {
  const std::string dir = temporary_directory();
  const auto run = run_program(termes_cli + " compile " + moat);
  CHECK(run.status == 10);
  CHECK_THAT(run.err, Catch::Contains("the ring of") && Catch::Contains("corner"));
  CHECK_THAT(run.err, Catch::Contains("suggestion: changing (") &&
                          Catch::Contains("from a hole to height 1 makes it buildable") &&
                          Catch::Contains("termes repair --allow-add"));
  // --suggest-seconds 0: no suggestion.
  const auto plain = run_program(termes_cli + " compile " + moat + " --suggest-seconds 0");
  CHECK(plain.status == 10);
  CHECK_THAT(plain.err, !Catch::Contains("suggestion"));

  // The repair the suggestion names: exit 0, one addition, written and buildable.
  const auto repaired = run_program(termes_cli + " repair " + moat + " --allow-add " + "--output " +
                                    dir + "/fixed.txt");
  CHECK(repaired.status == 0);
  CHECK_THAT(repaired.err, Catch::Contains("1 change (proved the fewest)") &&
                               Catch::Contains(": 0 -> 1") && Catch::Contains("checked in"));
  const termes::Structure fixed = termes::read_structure_file(dir + "/fixed.txt");
  CHECK(termes::run_compiler(*termes::builtin_compilers().find("exact"), fixed).status ==
        termes::CompileStatus::map);
  // Without --allow-add heights alone cannot mend it, and the message says what would.
  const auto heights = run_program(termes_cli + " repair " + moat);
  CHECK(heights.status == 10);
  CHECK_THAT(heights.err, Catch::Contains("--allow-add"));
}

TEST_CASE("termes compile: the decision and the explanation are timed apart", "[cli]") {
  // A bay whose refutation needs the solver (no certificate applies): its conflicting
  // locations are shrunk after the verdict, and the summary says how long each took.
  // (Timings themselves are measured in docs/results.md, not asserted.)
  const std::string dir = temporary_directory();
  // Level ground at 2, a block at 4 entered over a two-cell ramp at 3 on its north side only.
  std::string bay;
  for (int r = 0; r < 24; ++r) {
    for (int c = 0; c < 24; ++c) {
      const int h = r >= 20 && r <= 22 && c >= 20 && c <= 22 ? 4
                    : r == 19 && (c == 20 || c == 21)        ? 3
                                                             : 2;
      bay += std::to_string(h) + (r == 0 && c == 0 ? "S " : r == 23 && c == 23 ? "E " : " ");
    }
    bay += '\n';
  }
  write_file(dir + "/bay.txt", bay);
  const auto run = run_program(termes_cli + " compile " + dir + "/bay.txt --statistics");
  REQUIRE(run.status == 10);
  CHECK_THAT(run.err,
             Catch::Contains("; explained in ") && Catch::Contains("explanation_seconds: "));
  // explain-seconds takes a number or auto, and says so when refused.
  CHECK(run_program(termes_cli + " compile " + dir + "/bay.txt --explain-seconds auto").status ==
        10);
  const auto bad = run_program(termes_cli + " compile " + dir + "/bay.txt --explain-seconds soon");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("or auto"));
}
