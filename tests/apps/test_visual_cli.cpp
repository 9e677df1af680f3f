// `termes render --format iso` (SVG and PNG) and `termes simulate --replay/--compare` as users
// run them (docs/visual.md).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_program.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"

namespace {

namespace fs = std::filesystem;
using termes::testing::ProgramRun;
using termes::testing::run_termes;
using termes::testing::slurp;

// A scratch folder with a 6 x 6 random buildable structure s.txt and its map s-map.json, and a
// 5 x 5 one (other.txt, other.json).
struct TwoStructuresScratch {
  fs::path folder;
  TwoStructuresScratch() {
    folder = fs::temp_directory_path() / ("termes-visual-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    for (const auto& [name, size] : {std::pair{"s", 6u}, std::pair{"other", 5u}}) {
      const termes::GeneratedStructure g =
          termes::generate(termes::Family::random_buildable, {size, 3, 3});
      std::ofstream(folder / (std::string(name) + ".txt")) << termes::format_structure(g.structure);
      std::ofstream(folder /
                    (std::string(name) + (name == std::string("s") ? "-map" : "") + ".json"))
          << termes::format_map_json(g.structure, *g.witness);
    }
  }
  ~TwoStructuresScratch() { fs::remove_all(folder); }
  std::string path(const std::string& name) const { return (folder / name).string(); }
};

}  // namespace

TEST_CASE("termes render --format iso draws SVG, and PNG through rsvg-convert",
          "[cli][render][iso]") {
  const TwoStructuresScratch scratch;
  const ProgramRun svg = run_termes("render " + scratch.path("s.txt") + " " +
                                    scratch.path("s-map.json") + " --format iso --quiet");
  REQUIRE(svg.status == 0);
  CHECK_THAT(svg.out, Catch::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_THAT(svg.out, Catch::Contains("data-mode=\"bricks\""));
  CHECK_THAT(svg.out, Catch::Contains("marker-end=\"url(#arrow)\""));
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) {
    WARN("rsvg-convert is not installed (Debian librsvg2-bin): the PNG output is not tested");
    return;
  }
  const ProgramRun png = run_termes("render " + scratch.path("s.txt") + " --format iso --output " +
                                    scratch.path("s.png"));
  REQUIRE(png.status == 0);
  CHECK(slurp(scratch.path("s.png")).substr(0, 8) == "\x89PNG\r\n\x1a\n");
}

TEST_CASE("termes render --format iso refuses what it cannot draw, with exit 2",
          "[cli][render][iso]") {
  const TwoStructuresScratch scratch;
  const ProgramRun ascii_png =
      run_termes("render " + scratch.path("s.txt") + " --output " + scratch.path("a.png"));
  CHECK(ascii_png.status == 2);
  CHECK_THAT(ascii_png.err,
             Catch::Contains("a.png") && Catch::Contains("needs --format svg or --format iso"));
  CHECK_FALSE(fs::exists(scratch.path("a.png")));
  const ProgramRun unknown = run_termes("render " + scratch.path("s.txt") + " --format cube");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("--format") && Catch::Contains("iso"));
  const ProgramRun nowhere =
      run_termes("render " + scratch.path("s.txt") + " --format iso --output " +
                 scratch.path("no-such-folder/s.png"));
  CHECK(nowhere.status == 2);
  CHECK_THAT(nowhere.err, Catch::Contains("does not exist"));
  // A large structure drops the arrows and says so.
  const termes::GeneratedStructure big =
      termes::generate(termes::Family::random_buildable, {100, 1, 3});
  std::ofstream(scratch.path("big.txt")) << termes::format_structure(big.structure);
  std::ofstream(scratch.path("big.json")) << termes::format_map_json(big.structure, *big.witness);
  const ProgramRun surface =
      run_termes("render " + scratch.path("big.txt") + " " + scratch.path("big.json") +
                 " --format iso --output " + scratch.path("big.svg"));
  CHECK(surface.status == 0);
  CHECK_THAT(surface.err, Catch::Contains("arrows are left out"));
  CHECK_THAT(slurp(scratch.path("big.svg")), Catch::Contains("data-mode=\"surface\""));
}

TEST_CASE("termes simulate --replay writes the page and leaves the CSV as it was",
          "[cli][simulate][replay]") {
  const TwoStructuresScratch scratch;
  const std::string simulate = "simulate " + scratch.path("s.txt") + " " +
                               scratch.path("s-map.json") + " --robots 3 --runs 2";
  const ProgramRun plain = run_termes(simulate);
  REQUIRE(plain.status == 0);
  const ProgramRun replayed = run_termes(simulate + " --replay " + scratch.path("r.html"));
  REQUIRE(replayed.status == 0);
  CHECK(replayed.out == plain.out);
  CHECK_THAT(replayed.err, Catch::Contains("replay: " + scratch.path("r.html")));
  const std::string page = slurp(scratch.path("r.html"));
  CHECK_THAT(page, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(page, Catch::Contains("s-map.json: uniform probabilities (the map has none)"));

  // --compare: the same run along a second map, beside the first; its result on stderr.
  const ProgramRun compared =
      run_termes(simulate + " --uniform --replay " + scratch.path("c.html") + " --compare " +
                 scratch.path("s-map.json"));
  REQUIRE(compared.status == 0);
  CHECK_THAT(compared.err,
             Catch::Contains("compare: " + scratch.path("s-map.json") + ": seed 1, completed"));
  CHECK_THAT(compared.err, Catch::Contains("2 runs"));
  // The same map, seed and options: the comparison repeats the first CSV row.
  const std::string first_row = compared.out.substr(compared.out.find('\n') + 1);
  const std::string steps = first_row.substr(0, first_row.find('\n'));  // 1,1,completed,N,T,W
  const std::string counts = steps.substr(steps.find("completed,") + 10);
  const std::size_t c1 = counts.find(','), c2 = counts.rfind(',');
  CHECK_THAT(compared.err, Catch::Contains(counts.substr(0, c1) + " steps, " +
                                           counts.substr(c1 + 1, c2 - c1 - 1) + " trips, " +
                                           counts.substr(c2 + 1) + " wasted trips"));
}

TEST_CASE("termes simulate --replay and --compare refuse bad input with exit 2",
          "[cli][simulate][replay]") {
  const TwoStructuresScratch scratch;
  const std::string simulate =
      "simulate " + scratch.path("s.txt") + " " + scratch.path("s-map.json");
  const ProgramRun alone = run_termes(simulate + " --compare " + scratch.path("s-map.json"));
  CHECK(alone.status == 2);
  CHECK_THAT(alone.err, Catch::Contains("--compare") && Catch::Contains("--replay"));
  std::ofstream(scratch.path("bad.json")) << "{ \"format\": \"termes-map/1\",\n  \"rows\": x }";
  const ProgramRun bad = run_termes(simulate + " --replay " + scratch.path("r.html") +
                                    " --compare " + scratch.path("bad.json"));
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains(scratch.path("bad.json") + ":2:"));
  const ProgramRun other = run_termes(simulate + " --replay " + scratch.path("r.html") +
                                      " --compare " + scratch.path("other.json"));
  CHECK(other.status == 2);
  CHECK_THAT(other.err, Catch::Contains(scratch.path("other.json")));
  CHECK_FALSE(fs::exists(scratch.path("r.html")));
  const ProgramRun nowhere = run_termes(simulate + " --replay " + scratch.path("missing/r.html"));
  CHECK(nowhere.status == 2);
  CHECK_THAT(nowhere.err, Catch::Contains("does not exist"));
  CHECK(nowhere.out.empty());  // refused before any run
}
