// `termes optimize` and `termes simulate` as users run them (docs/guide.md).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "termes/generators.hpp"
#include "termes/map_json.hpp"
#include "termes/optimization.hpp"
#include "termes/probabilities.hpp"
#include "termes/structure_format.hpp"
#include "termes/validator.hpp"

namespace {

namespace fs = std::filesystem;

struct ProgramRun {
  int status = -1;
  std::string output;  // standard output and standard error together
};

ProgramRun run_termes(const std::string& arguments) {
  const std::string command =
      std::string(TERMES_BINARY_DIR "/apps/termes/termes ") + arguments + " 2>&1";
  ProgramRun run;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A scratch folder with a 6 x 6 random buildable structure and its generator's map.
struct Scratch {
  fs::path folder;
  termes::GeneratedStructure generated =
      termes::generate(termes::Family::random_buildable, {6, 3, 4});
  Scratch() {
    folder = fs::temp_directory_path() / ("termes-optimize-simulate-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::ofstream(folder / "s.txt") << termes::format_structure(generated.structure);
    std::ofstream(folder / "m.json")
        << termes::format_map_json(generated.structure, *generated.witness);
  }
  ~Scratch() { fs::remove_all(folder); }
  std::string path(const std::string& name) const { return (folder / name).string(); }
};

}  // namespace

TEST_CASE("termes optimize writes a valid map with feasible probabilities", "[cli][optimize]") {
  const Scratch scratch;
  for (const char* method : {"slsqp", "gradient"}) {
    INFO(method);
    const ProgramRun run = run_termes(
        "optimize " + scratch.path("s.txt") + " " + scratch.path("m.json") + " --method " + method +
        " --output " + scratch.path("o.json") + " --heatmap-before " + scratch.path("before.svg") +
        " --heatmap-after " + scratch.path("after.svg"));
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains(std::string("optimize (") + method + "): objective"));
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

TEST_CASE("termes simulate prints one row per run and the summary", "[cli][simulate]") {
  const Scratch scratch;
  const ProgramRun run = run_termes("simulate " + scratch.path("s.txt") + " " +
                                    scratch.path("m.json") + " --robots 3 --runs 3 --seed 7");
  REQUIRE(run.status == 0);
  CHECK_THAT(run.output,
             Catch::StartsWith("run,seed,outcome,steps,trips,wasted_trips\n1,7,completed,"));
  CHECK_THAT(run.output, Catch::Contains("\n3,9,completed,"));
  CHECK_THAT(run.output, Catch::Contains("steps: mean "));
  CHECK_THAT(run.output, Catch::Contains("(3 of 3 runs completed, 3 robots)"));
  // Deterministic: the same command prints the same.
  CHECK(run_termes("simulate " + scratch.path("s.txt") + " " + scratch.path("m.json") +
                   " --robots 3 --runs 3 --seed 7")
            .output == run.output);
  // The step limit makes runs incomplete: exit 1.
  const ProgramRun limited = run_termes("simulate " + scratch.path("s.txt") + " " +
                                        scratch.path("m.json") + " --max-steps 3");
  CHECK(limited.status == 1);
  CHECK_THAT(limited.output, Catch::Contains("1,1,step-limit,3,"));
}

TEST_CASE("optimize and simulate refuse bad input with exit 2", "[cli][optimize][simulate]") {
  const Scratch scratch;
  std::ofstream(scratch.path("bad.json")) << "{ \"format\": \"termes-map/1\",\n  \"rows\": x }";
  for (const char* command : {"optimize", "simulate"}) {
    INFO(command);
    const ProgramRun bad_json = run_termes(std::string(command) + " " + scratch.path("s.txt") +
                                           " " + scratch.path("bad.json"));
    CHECK(bad_json.status == 2);
    CHECK_THAT(bad_json.output, Catch::Contains(scratch.path("bad.json") + ":2:"));
    const ProgramRun missing = run_termes(std::string(command) + " " + scratch.path("none.txt") +
                                          " " + scratch.path("m.json"));
    CHECK(missing.status == 2);
    CHECK_THAT(missing.output, Catch::Contains(scratch.path("none.txt")));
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
  CHECK_THAT(invalid.output, Catch::Contains("not a valid map"));
  const ProgramRun bad_bound = run_termes("optimize " + scratch.path("s.txt") + " " +
                                          scratch.path("m.json") + " --min-probability 0.9");
  CHECK(bad_bound.status == 2);
  CHECK_THAT(bad_bound.output, Catch::Contains("minimum transition probability"));
}
