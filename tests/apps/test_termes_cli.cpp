// `termes validate | render | generate | compile` as a user runs them: exit statuses, messages.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support/run_program.hpp"
#include "termes/io/structure_format.hpp"

using termes::testing::examples;
using termes::testing::run_program;
using termes::testing::temporary_directory;
using termes::testing::termes_cli;
using termes::testing::write_file;

TEST_CASE("termes --help and every subcommand's --help exit 0", "[cli]") {
  CHECK(run_program(termes_cli + " --help").status == 0);
  for (const char* sub : {"compile", "validate", "generate", "render"}) {
    const auto run = run_program(termes_cli + " " + sub + " --help");
    INFO(sub);
    CHECK(run.status == 0);
    CHECK_THAT(run.out, Catch::Contains("Usage"));
  }
}

TEST_CASE("usage errors exit 2 with a message", "[cli]") {
  CHECK(run_program(termes_cli).status == 2);
  CHECK(run_program(termes_cli + " frobnicate").status == 2);
  CHECK(run_program(termes_cli + " validate only-one-argument.txt").status == 2);
  const auto bad_family = run_program(termes_cli + " generate bogus --size 3");
  CHECK(bad_family.status == 2);
  CHECK_THAT(bad_family.err, Catch::Contains("bogus"));
  CHECK(run_program(termes_cli + " compile " + examples + "developers.txt --compiler nonexistent")
            .status == 2);
  CHECK(run_program(termes_cli + " render " + examples + "developers.txt --format png").status ==
        2);
}

TEST_CASE("termes validate: 0 for a valid map", "[cli]") {
  const auto run = run_program(termes_cli + " validate " + examples + "developers.txt " + examples +
                               "developers-map.json");
  CHECK(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("valid map"));
}

TEST_CASE("termes validate: 1 and one line per violation for an invalid map", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/s.txt", "1S 1 1\n1 1 1\n1 1 1E\n");
  // Everything east/south except (1,1)<-(1,2): inputs from west and east at (1,1).
  write_file(dir + "/m.json", R"({ "format": "termes-map/1", "rows": 3, "cols": 3,
    "heights": [[1,1,1],[1,1,1],[1,1,1]], "start": [0,0], "exits": [[2,2]],
    "edges": [[0,0,0,1],[0,1,0,2],[1,0,1,1],[1,2,1,1],[2,0,2,1],[2,1,2,2],
              [0,0,1,0],[1,0,2,0],[0,1,1,1],[1,1,2,1],[0,2,1,2],[1,2,2,2]] })");
  const auto run = run_program(termes_cli + " validate " + dir + "/s.txt " + dir + "/m.json");
  CHECK(run.status == 1);
  CHECK_THAT(run.out, Catch::StartsWith("property 2 at (1,1): inputs from both"));
  CHECK_THAT(run.err, Catch::Contains("invalid map: 1 violation"));
}

TEST_CASE("malformed inputs exit 2 with FILE:LINE:COL", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/bad.txt", "1S 1\n1 x 1E\n");
  const auto structure = run_program(termes_cli + " render " + dir + "/bad.txt");
  CHECK(structure.status == 2);
  CHECK_THAT(structure.err, Catch::StartsWith(dir + "/bad.txt:2:3: expected a height"));

  write_file(dir + "/bad.json", "{ \"format\": \"termes-map/1\",\n  \"edges\": [[0,0,0,9]]");
  const auto map =
      run_program(termes_cli + " validate " + examples + "developers.txt " + dir + "/bad.json");
  CHECK(map.status == 2);
  CHECK_THAT(map.err, Catch::StartsWith(dir + "/bad.json:2:"));

  const auto missing = run_program(termes_cli + " validate /nonexistent.txt " + dir + "/bad.json");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("/nonexistent.txt: cannot open"));
}

TEST_CASE("a map made for another structure is refused with exit 2", "[cli]") {
  const std::string dir = temporary_directory();
  write_file(dir + "/other.txt", "1 1S 2 2E\n1 1 3 3\n1 1 1 3\n2 1 1 1\n");
  const auto run = run_program(termes_cli + " validate " + dir + "/other.txt " + examples +
                               "developers-map.json");
  CHECK(run.status == 2);
  CHECK_THAT(run.err, Catch::Contains("different structure: the height at (3,3)"));
}

TEST_CASE("termes generate writes structures that read back and --witness a valid map", "[cli]") {
  const std::string dir = temporary_directory();
  const auto run =
      run_program(termes_cli + " generate random-buildable --size 12 --seed 4 --output " + dir +
                  "/s.txt --witness " + dir + "/w.json");
  REQUIRE(run.status == 0);
  const auto structure = termes::read_structure_file(dir + "/s.txt");
  CHECK(structure.location_count() == 144);
  CHECK(run_program(termes_cli + " validate " + dir + "/s.txt " + dir + "/w.json").status == 0);
  const auto rafts = run_program(termes_cli + " generate rafts --size 7");
  CHECK(rafts.status == 0);
  CHECK_THAT(rafts.out, Catch::Contains("# unbuildable: "));
  CHECK(run_program(termes_cli + " generate rafts --size 3").status == 2);
  CHECK(run_program(termes_cli + " generate rafts --size 7 --witness " + dir + "/x.json").status ==
        2);
}

TEST_CASE("termes render: ASCII and SVG, with a validation line for a map", "[cli]") {
  const std::string both = examples + "developers.txt " + examples + "developers-map.json";
  const auto ascii = run_program(termes_cli + " render " + both);
  CHECK(ascii.status == 0);
  CHECK_THAT(ascii.out, Catch::StartsWith("1  < 1S > 2  > 2E\n"));
  CHECK_THAT(ascii.err, Catch::Contains("validation: valid map"));
  const auto svg = run_program(termes_cli + " render " + both + " --format svg");
  CHECK(svg.status == 0);
  CHECK_THAT(svg.out, Catch::StartsWith("<svg"));
  const auto stdin_run = run_program("printf '1S 1E\\n' | " + termes_cli + " render -");
  CHECK(stdin_run.status == 0);
  CHECK(stdin_run.out == "1S   1E\n");
}

TEST_CASE("termes render --compiler draws where breadth-first disassembly got stuck", "[cli]") {
  const auto run =
      run_program(termes_cli + " render " + examples + "developers.txt --compiler bfd-planar");
  CHECK(run.status == 11);  // drawn, and the compiler was undecided
  // The picture README.md shows: the cells BFD could not remove are starred.
  CHECK(run.out ==
        "1    1S   2*   2E\n\n1    1  | 3*   3\n         ---\n1    1    1  | 3\n\n2    1    1    "
        "2\n");
  CHECK_THAT(run.err, Catch::Contains("bfd-planar: undecided"));
  const auto exact =
      run_program(termes_cli + " render " + examples + "developers.txt --compiler exact");
  CHECK(exact.status == 0);
  CHECK_THAT(exact.err, Catch::Contains("validation: valid map"));
}

TEST_CASE("hostile input: numbers, directories, long tokens, huge grids, missing folders",
          "[cli][robustness]") {
  const std::string developers = examples + "developers.txt";
  // Negative and overlong numbers are refused by name, not wrapped to 2^64 - 1.
  const auto negative = run_program(termes_cli + " generate flat --size 5 --seed -1");
  CHECK(negative.status == 2);
  CHECK_THAT(negative.err, Catch::Contains("--seed: expected a whole number"));
  const auto huge = run_program(termes_cli + " compile " + developers +
                                " --node-limit 99999999999999999999999999999999");
  CHECK(huge.status == 2);
  CHECK_THAT(huge.err, Catch::Contains("a number with 32 digits"));
  // A directory as input is bad input (exit 2, "FILE: what"), not an internal error.
  const auto directory = run_program(termes_cli + " compile /tmp");
  CHECK(directory.status == 2);
  CHECK_THAT(directory.err, Catch::Contains("/tmp: is a directory"));
  // An unknown subcommand is named.
  const auto unknown = run_program(termes_cli + " frobnicate");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown subcommand 'frobnicate'"));
  // A long token with escape bytes is cut and escaped.
  const std::string dir = temporary_directory();
  write_file(dir + "/escape.txt", "1S 1E\n1x" + std::string(200, '\x1b') + "\n");
  const auto escaped = run_program(termes_cli + " compile " + dir + "/escape.txt");
  CHECK(escaped.status == 2);
  CHECK_THAT(escaped.err, Catch::Contains("\\x1b"));
  CHECK_THAT(escaped.err, Catch::Contains("(202 bytes)"));
  CHECK(escaped.err.find('\x1b') == std::string::npos);
  CHECK(escaped.err.size() < 600);
  // A grid past --max-locations is refused with its size; short rows are padded with a warning.
  std::string wide_row;
  for (int k = 0; k < 3000; ++k) wide_row += "1 ";
  write_file(dir + "/wide.txt", "1S 1E\n" + wide_row + "\n");
  const auto wide = run_program(termes_cli + " compile " + dir + "/wide.txt --max-locations 5000");
  CHECK(wide.status == 2);
  CHECK_THAT(wide.err, Catch::Contains("2 rows x 3000 columns = 6000 cells"));
  const auto padded = run_program(termes_cli + " compile " + dir + "/wide.txt --quiet");
  CHECK_THAT(padded.err, !Catch::Contains("padded"));
  const auto warned = run_program(termes_cli + " compile " + dir + "/wide.txt --time-limit 5");
  CHECK_THAT(warned.err, Catch::Contains("row 1 has 2 of 3000 columns; padded with holes"));
  // The output folder is checked before the work starts.
  const auto missing =
      run_program(termes_cli + " compile " + developers + " --output /nonexistent-folder/map.json");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("the folder '/nonexistent-folder' does not exist"));
  // An option the chosen compiler ignores is an error.
  const auto ignored = run_program(termes_cli + " compile " + developers +
                                   " --compiler exact --variable-ordering input");
  CHECK(ignored.status == 2);
  CHECK_THAT(ignored.err, Catch::Contains("exact has no such orderings"));
  // render takes the compiler's limits; --version everywhere.
  CHECK(run_program(termes_cli + " render " + developers + " --compiler exact --time-limit 5")
            .status == 0);
  CHECK_THAT(run_program(termes_cli + " --version").out, Catch::Contains("termes 0."));
  CHECK(run_program(termes_cli + " validate " + developers + " " + examples +
                    "developers.txt --quiet")
            .status == 2);
}

TEST_CASE(
    "termes generate terrain and termes compile --compiler sat with parameters and "
    "statistics",
    "[cli][sat]") {
  const std::string dir = temporary_directory();
  const auto generated = run_program(termes_cli +
                                     " generate terrain --size 20 --holes 0.1 "
                                     "--seed 5 --exits 2 --output " +
                                     dir + "/t.txt");
  REQUIRE(generated.status == 0);
  const termes::Structure s = termes::read_structure_file(dir + "/t.txt");
  CHECK(s.exits().size() == 2);
  const auto compiled = run_program(termes_cli + " compile " + dir +
                                    "/t.txt --compiler sat "
                                    "--set phases=none --set implied=both-ways "
                                    "--statistics --output " +
                                    dir + "/m.json");
  CHECK((compiled.status == 0 || compiled.status == 10));
  CHECK_THAT(compiled.err, Catch::Contains("sat: "));
  CHECK_THAT(compiled.err, Catch::Contains("clauses: "));
  CHECK_THAT(compiled.err, Catch::Contains("peak_rss_kb: "));
  if (compiled.status == 0)
    CHECK(run_program(termes_cli + " validate " + dir + "/t.txt " + dir + "/m.json").status == 0);
  const auto unknown =
      run_program(termes_cli + " compile " + dir + "/t.txt --compiler sat --set x=1");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("no parameter 'x'"));
  const auto malformed = run_program(termes_cli + " compile " + dir + "/t.txt --set novalue");
  CHECK(malformed.status == 2);
  CHECK_THAT(malformed.err, Catch::Contains("expected NAME=VALUE"));
  const auto help = run_program(termes_cli + " compile --help");
  CHECK_THAT(help.out, Catch::Contains("--set implied=..."));
  CHECK(run_program(termes_cli + " generate terrain --size 20 --holes 0.9").status == 2);
}

TEST_CASE(
    "termes compile: an unbuildable structure without a certificate names the conflicting "
    "locations",
    "[cli][sat]") {
  const std::string dir = temporary_directory();
  // A bay: the raised block can only be entered and left through its two-cell ramp.
  write_file(dir + "/bay.txt",
             "2S 2 2 2 2 2 2 2\n"
             "2 2 2 2 2 2 2 2\n"
             "2 2 2 2 2 2 2 2\n"
             "2 2 2 3 3 2 2 2\n"
             "2 2 2 4 4 4 2 2\n"
             "2 2 2 4 4 4 2 2\n"
             "2 2 2 4 4 4 2 2\n"
             "2 2 2 2 2 2 2 2E\n");
  const auto run = run_program(termes_cli + " compile " + dir + "/bay.txt --format ascii");
  CHECK(run.status == 10);
  CHECK_THAT(run.err, Catch::Contains("cannot be ordered together"));
  CHECK_THAT(run.err, Catch::Contains("proved minimal"));
  CHECK_THAT(run.out, Catch::Contains("4*"));  // the set is drawn
}

TEST_CASE("a very large SVG is announced before it is drawn", "[cli][robustness]") {
  const std::string dir = termes::testing::temporary_directory();
  // 400 x 400 flat: about 30 MB of SVG; 100 x 100: about 2 MB, no warning.
  for (const int size : {100, 400}) {
    INFO(size);
    const std::string structure = dir + "/flat" + std::to_string(size) + ".txt";
    REQUIRE(run_program(termes_cli + " generate flat --size " + std::to_string(size) +
                        " --output " + structure)
                .status == 0);
    const auto run = run_program(termes_cli + " render " + structure + " --format svg --output " +
                                 dir + "/out.svg");
    CHECK(run.status == 0);
    if (size == 400)
      CHECK_THAT(run.err, Catch::Contains("warning: the SVG of 400 x 400 cells will be about"));
    else
      CHECK(run.err.empty());
    const auto quiet = run_program(termes_cli + " render " + structure +
                                   " --format svg --quiet --output " + dir + "/out.svg");
    CHECK(quiet.err.empty());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("compile and render say how fast robots would build along the map, and --objective",
          "[cli][quality]") {
  const std::string developers = examples + "developers.txt";
  const auto compiled = run_program(termes_cli + " compile " + developers);
  CHECK(compiled.status == 0);
  CHECK_THAT(compiled.err, Catch::Contains("construction (5 robots): uniform: smallest P_i "));
  CHECK_THAT(compiled.err, Catch::Contains("; optimised (J "));
  CHECK_THAT(compiled.err, Catch::Contains(" steps (per brick: "));
  CHECK(run_program(termes_cli + " compile " + developers + " --quiet").err.empty());
  const auto rendered =
      run_program(termes_cli + " render " + developers + " " + examples + "developers-map.json");
  CHECK(rendered.status == 0);
  CHECK_THAT(rendered.err, Catch::Contains("construction (5 robots): uniform: "));
  // --objective: exact's choice among maps; the first map found with any; refused elsewhere.
  const auto any = run_program(termes_cli + " compile " + developers + " --objective any");
  CHECK(any.status == 0);
  const auto wrong = run_program(termes_cli + " compile " + developers +
                                 " --compiler location-csp --objective any");
  CHECK(wrong.status == 2);
  CHECK_THAT(wrong.err, Catch::Contains("--objective: location-csp has no choice among maps"));
  CHECK(run_program(termes_cli + " compile " + developers + " --objective fastest").status == 2);
}
