// `termes optimize` and `termes simulate` as users run them (docs/guide.md).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/run_program.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

namespace {

namespace fs = std::filesystem;

using termes::testing::ProgramRun;
using termes::testing::run_termes;

// A scratch folder with a 6 x 6 random buildable structure and its generator's map.
struct StructureAndMapScratch {
  fs::path folder;
  termes::GeneratedStructure generated =
      termes::generate(termes::Family::random_buildable, {6, 3, 4});
  StructureAndMapScratch() {
    folder = fs::temp_directory_path() / ("termes-optimize-simulate-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::ofstream(folder / "s.txt") << termes::format_structure(generated.structure);
    std::ofstream(folder / "m.json")
        << termes::format_map_json(generated.structure, *generated.witness);
  }
  ~StructureAndMapScratch() { fs::remove_all(folder); }
  std::string path(const std::string& name) const { return (folder / name).string(); }
};

}  // namespace

TEST_CASE("termes optimize writes a valid map with feasible probabilities", "[cli][optimize]") {
  const StructureAndMapScratch scratch;
  for (const char* method : {"slsqp", "gradient"}) {
    INFO(method);
    const ProgramRun run = run_termes(
        "optimize " + scratch.path("s.txt") + " " + scratch.path("m.json") + " --method " + method +
        " --output " + scratch.path("o.json") + " --heatmap-before " + scratch.path("before.svg") +
        " --heatmap-after " + scratch.path("after.svg"));
    REQUIRE(run.status == 0);
    CHECK_THAT(run.err, Catch::Contains(std::string("optimize (") + method + "): objective"));
    const termes::MapFile file = termes::read_map_file(scratch.path("o.json"));
    CHECK(termes::validate_map(file.structure, file.map).valid());
    REQUIRE(file.map.has_probabilities());
    const termes::TransitionGraph graph(file.structure, file.map);
    const auto p = termes::transition_probabilities_of(graph, file.map);
    CHECK(termes::constraint_violation(graph, p, 0.01) < 1e-9);
    const termes::VisitingObjective objective(graph, termes::unit_demand(graph));
    CHECK(objective.value(p) < objective.value(termes::uniform_transition_probabilities(graph)));
    for (const char* svg : {"before.svg", "after.svg"}) {
      std::ifstream in(scratch.path(svg));
      std::stringstream text;
      text << in.rdbuf();
      CHECK_THAT(text.str(), Catch::StartsWith("<svg"));
    }
  }
}

TEST_CASE("optimize's time limit covers reading and writing", "[cli][optimize][limits]") {
  const StructureAndMapScratch scratch;
  // Reading alone takes longer than a microsecond: nothing is optimised or written.
  const ProgramRun none =
      run_termes("optimize " + scratch.path("s.txt") + " " + scratch.path("m.json") +
                 " --time-limit 0.000001 --output " + scratch.path("late.json"));
  // Depending on where the limit strikes: while reading ("reached while reading and checking
  // the input"), or after, when the time to write would not fit ("leaves no time to optimise").
  CHECK(none.status == 11);
  CHECK_THAT(none.err, Catch::Contains("time limit of 1e-06 s"));
  CHECK_THAT(none.err, Catch::Contains("nothing written"));
  CHECK_FALSE(fs::exists(scratch.path("late.json")));
  // A missing output folder is reported before any work.
  const ProgramRun nowhere =
      run_termes("optimize " + scratch.path("s.txt") + " " + scratch.path("m.json") + " --output " +
                 scratch.path("no-such-folder/o.json"));
  CHECK(nowhere.status == 2);
  CHECK_THAT(nowhere.err, Catch::Contains("does not exist"));
  // A limit with room to spare changes nothing.
  CHECK(run_termes("optimize " + scratch.path("s.txt") + " " + scratch.path("m.json") +
                   " --time-limit 60 --quiet --output " + scratch.path("o.json"))
            .status == 0);
  CHECK(termes::read_map_file(scratch.path("o.json")).map.has_probabilities());
}

TEST_CASE("termes simulate prints one row per run and the summary", "[cli][simulate]") {
  const StructureAndMapScratch scratch;
  const ProgramRun run = run_termes("simulate " + scratch.path("s.txt") + " " +
                                    scratch.path("m.json") + " --robots 3 --runs 3 --seed 7");
  REQUIRE(run.status == 0);
  // Standard output is one CSV: the header and a row of six fields per run, nothing else.
  CHECK_THAT(run.out,
             Catch::StartsWith("run,seed,outcome,steps,trips,wasted_trips\n1,7,completed,"));
  CHECK_THAT(run.out, Catch::Contains("\n3,9,completed,"));
  std::istringstream rows(run.out);
  std::size_t row_count = 0;
  for (std::string row; std::getline(rows, row); ++row_count)
    CHECK(std::count(row.begin(), row.end(), ',') == 5);
  CHECK(row_count == 4);
  // The summary, and the note that the map has no probabilities, are on standard error.
  CHECK_THAT(run.err, Catch::Contains("steps: mean "));
  CHECK_THAT(run.err, Catch::Contains("(3 of 3 runs completed, 3 robots)"));
  CHECK_THAT(run.err, Catch::Contains("has no transition probabilities"));
  CHECK_THAT(run.err, Catch::Contains("termes optimize"));
  // Deterministic: the same command prints the same.
  const ProgramRun again = run_termes("simulate " + scratch.path("s.txt") + " " +
                                      scratch.path("m.json") + " --robots 3 --runs 3 --seed 7");
  CHECK(again.out == run.out);
  CHECK(again.err == run.err);
  // The step limit makes runs incomplete: exit 1.
  const ProgramRun limited = run_termes("simulate " + scratch.path("s.txt") + " " +
                                        scratch.path("m.json") + " --max-steps 3 --quiet");
  CHECK(limited.status == 1);
  CHECK_THAT(limited.out, Catch::Contains("1,1,step-limit,3,"));
  CHECK(limited.err == "steps: no run of 1 completed\n");
  // The time limit covers reading the input too.
  const ProgramRun late = run_termes("simulate " + scratch.path("s.txt") + " " +
                                     scratch.path("m.json") + " --time-limit 0.000001");
  CHECK(late.status == 11);
  CHECK(late.out.find("completed") == std::string::npos);
}

TEST_CASE("validate and simulate check the map's probabilities", "[cli][simulate][probabilities]") {
  const StructureAndMapScratch scratch;
  // One structure with a steep edge that its map directs: (1,2) -> (2,2), heights 3 and 1.
  std::ofstream(scratch.path("steep.txt")) << "1S 2 3\n1 2 3\n1 1 1E\n";
  REQUIRE(run_termes("compile " + scratch.path("steep.txt") + " --output " +
                     scratch.path("steep.json") + " --quiet")
              .status == 0);
  REQUIRE(run_termes("optimize " + scratch.path("steep.txt") + " " + scratch.path("steep.json") +
                     " --output " + scratch.path("good.json") + " --quiet")
              .status == 0);
  const std::string structure = scratch.path("steep.txt");
  const ProgramRun good = run_termes("validate " + structure + " " + scratch.path("good.json"));
  CHECK(good.status == 0);
  CHECK(good.out == "valid map: 9 locations, probabilities sum to 1\n");
  const ProgramRun simulated =
      run_termes("simulate " + structure + " " + scratch.path("good.json"));
  CHECK(simulated.status == 0);
  CHECK_THAT(simulated.err, !Catch::Contains("no transition probabilities"));

  const termes::MapFile file = termes::read_map_file(scratch.path("good.json"));
  const termes::Structure& s = file.structure;
  const auto at = [&s](std::uint32_t r, std::uint32_t c) { return s.index(r, c); };
  REQUIRE(file.map.points(at(1, 2), at(2, 2)));
  REQUIRE(!s.traversable(at(1, 2), at(2, 2)));
  REQUIRE(file.map.points(at(0, 0), at(0, 1)));
  REQUIRE(file.map.points(at(0, 0), at(1, 0)));
  struct Broken {
    const char* name;
    termes::Map map;
    const char* line;
  };
  std::vector<Broken> broken;
  {  // The start's two edges: one loses its probability, the other keeps what it had.
    termes::Map m(s);
    for_each_adjacent_pair(
        s,
        [&](termes::Index a, termes::Index b) {
          if (file.map.points(a, b)) m.set_edge(a, b);
          if (file.map.points(b, a)) m.set_edge(b, a);
        });
    for_each_adjacent_pair(s, [&](termes::Index a, termes::Index b) {
      for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, a}})
        if (file.map.has_probability(u, v) && !(u == at(0, 0) && v == at(0, 1)))
          m.set_probability(u, v, file.map.probability(u, v));
    });
    broken.push_back(
        {"missing", m, "probabilities at (0,0): no probability for the edge to (0,1)"});
  }
  {
    termes::Map m = file.map;
    m.set_probability(at(0, 0), at(0, 1), 0.0);
    m.set_probability(at(0, 0), at(1, 0), 1.0);
    broken.push_back(
        {"zero", m, "probabilities at (0,0): 0 for the edge to (0,1): robots never take it"});
  }
  {
    termes::Map m = file.map;
    m.set_probability(at(0, 0), at(0, 1), 0.7);
    m.set_probability(at(0, 0), at(1, 0), 0.7);
    broken.push_back(
        {"sum", m, "probabilities at (0,0): the outgoing probabilities sum to 1.4, not 1"});
  }
  {
    termes::Map m = file.map;
    m.set_probability(at(1, 2), at(2, 2), 0.5);
    broken.push_back(
        {"steep", m,
         "probabilities at (1,2): 0.5 to (2,2), an edge robots cannot walk (heights 3 and 1)"});
  }
  for (const Broken& b : broken) {
    INFO(b.name);
    const std::string path = scratch.path(std::string(b.name) + ".json");
    std::ofstream(path) << termes::format_map_json(s, b.map);
    const ProgramRun invalid = run_termes("validate " + structure + " " + path);
    CHECK(invalid.status == 1);
    CHECK_THAT(invalid.out, Catch::Contains(b.line));
    CHECK_THAT(invalid.err, Catch::StartsWith("probabilities: 1 problem ("));
    const ProgramRun warned =
        run_termes("validate " + structure + " " + path + " --warn-probabilities");
    CHECK(warned.status == 0);
    CHECK(warned.out == "valid map: 9 locations\n");
    CHECK_THAT(warned.err, Catch::Contains(std::string("warning: ") + b.line));
    CHECK(run_termes("validate " + structure + " " + path + " --quiet").status == 1);

    const ProgramRun refused = run_termes("simulate " + structure + " " + path);
    CHECK(refused.status == 2);
    CHECK(refused.out.empty());
    CHECK_THAT(refused.err, Catch::Contains(path + ": " + b.line));
    CHECK_THAT(refused.err, Catch::Contains("--uniform"));
    CHECK_THAT(refused.err, Catch::Contains("termes optimize"));
    CHECK(run_termes("simulate " + structure + " " + path + " --uniform").status == 0);
    const ProgramRun anyway = run_termes("simulate " + structure + " " + path +
                                         " --warn-probabilities --max-steps 100000");
    CHECK_THAT(anyway.err, Catch::Contains("simulating anyway"));
    CHECK_THAT(anyway.out, Catch::StartsWith("run,seed,outcome,steps,trips,wasted_trips\n1,1,"));
  }
}

TEST_CASE("a deadlock report names why a robot cannot go on", "[cli][simulate]") {
  // A single row: the start's only edge has probability 0, so the one robot puts its brick on the
  // start and then cannot leave it.
  const StructureAndMapScratch scratch;
  std::ofstream(scratch.path("row.txt")) << "1S 1 1E\n";
  std::ofstream(scratch.path("row.json"))
      << "{\"format\":\"termes-map/1\",\"heights\":[[1,1,1]],\"start\":[0,0],"
         "\"exits\":[[0,2]],\"edges\":[[0,0,0,1],[0,1,0,2]],"
         "\"probabilities\":[[0,0,0,1,0],[0,1,0,2,1]]}";
  const ProgramRun run = run_termes("simulate " + scratch.path("row.txt") + " " +
                                    scratch.path("row.json") + " --robots 1 --warn-probabilities");
  CHECK(run.status == 1);
  CHECK_THAT(run.out, Catch::Contains("1,1,deadlock,"));
  CHECK_THAT(run.err, Catch::Contains("robot 1 at (0,0) (height 1); may go nowhere; not to (0,1) "
                                      "(its transition probability is 0)"));
}

TEST_CASE("optimize and simulate refuse bad input with exit 2", "[cli][optimize][simulate]") {
  const StructureAndMapScratch scratch;
  std::ofstream(scratch.path("bad.json")) << "{ \"format\": \"termes-map/1\",\n  \"rows\": x }";
  for (const char* command : {"optimize", "simulate"}) {
    INFO(command);
    const ProgramRun bad_json = run_termes(std::string(command) + " " + scratch.path("s.txt") +
                                           " " + scratch.path("bad.json"));
    CHECK(bad_json.status == 2);
    CHECK_THAT(bad_json.err, Catch::Contains(scratch.path("bad.json") + ":2:"));
    const ProgramRun missing = run_termes(std::string(command) + " " + scratch.path("none.txt") +
                                          " " + scratch.path("m.json"));
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::Contains(scratch.path("none.txt")));
  }
  // optimize needs a valid map: here (0,1) has inputs from west and east (Property 2).
  std::ofstream(scratch.path("flat.txt")) << "1S 1 1\n1 1 1\n1 1 1E\n";
  std::ofstream(scratch.path("opposing.json"))
      << "{\"format\":\"termes-map/1\",\"rows\":3,\"cols\":3,"
         "\"heights\":[[1,1,1],[1,1,1],[1,1,1]],\"start\":[0,0],\"exits\":[[2,2]],"
         "\"edges\":[[0,0,0,1],[0,2,0,1],[0,0,1,0],[0,1,1,1],[0,2,1,2],[1,0,1,1],[1,1,1,2],"
         "[1,0,2,0],[1,1,2,1],[1,2,2,2],[2,0,2,1],[2,1,2,2]]}";
  const ProgramRun invalid =
      run_termes("optimize " + scratch.path("flat.txt") + " " + scratch.path("opposing.json"));
  CHECK(invalid.status == 2);
  CHECK_THAT(invalid.err, Catch::Contains("not a valid map"));
  const ProgramRun bad_bound = run_termes("optimize " + scratch.path("s.txt") + " " +
                                          scratch.path("m.json") + " --min-probability 0.9");
  CHECK(bad_bound.status == 2);
  CHECK_THAT(bad_bound.err, Catch::Contains("minimum transition probability"));
}
