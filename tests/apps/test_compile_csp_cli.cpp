// `termes compile --compiler edge-csp | location-csp` as a user runs it: the exit statuses of
// docs/guide.md (0 map, 10 unbuildable, 11 undecided, 2 bad usage) and the messages.
#include <catch2/catch.hpp>

#include <fstream>

#include "support/run_program.hpp"

using termes::testing::examples;
using termes::testing::run_program;
using termes::testing::temporary_directory;
using termes::testing::termes_cli;

namespace {
const char* const csp_compilers[] = {"edge-csp", "location-csp"};

std::string write_structure(const std::string& name, const std::string& text) {
  const std::string path = temporary_directory() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}
}  // namespace

TEST_CASE("termes compile with a CSP compiler: 0 and a map for the bundled example",
          "[cli][csp-compilers]") {
  for (const std::string compiler : csp_compilers) {
    INFO(compiler);
    const auto run =
        run_program(termes_cli + " compile " + examples + "developers.txt --compiler " + compiler);
    CHECK(run.status == 0);
    CHECK_THAT(run.out, Catch::Contains("\"format\": \"termes-map/1\""));
    CHECK_THAT(run.err, Catch::Contains(compiler + ": map (16 locations)"));
    CHECK_THAT(run.err, Catch::Contains("valid map"));
  }
}

TEST_CASE("termes compile with a CSP compiler: 10 and the reason when unbuildable",
          "[cli][csp-compilers]") {
  // A walled-off pocket entered through one cell: only the search finds out.
  const std::string pocket =
      write_structure("pocket.txt", "1S 1 1 1E\n1 1 . .\n1 . 1 1\n1 1 1 1\n");
  for (const std::string compiler : csp_compilers) {
    INFO(compiler);
    const auto run = run_program(termes_cli + " compile " + pocket + " --compiler " + compiler);
    CHECK(run.status == 10);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::Contains("exhaustive search"));
  }
}

TEST_CASE("termes compile with a CSP compiler: 11 when a limit stops the search",
          "[cli][csp-compilers]") {
  // Unbuildable (a cut vertex before the bottom-right pocket), but the search needs millions of
  // nodes to find out.
  const std::string pocket = write_structure(
      "big-pocket.txt",
      "1S 1 1 1 1 1 1 1 1 1E\n1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1 1\n"
      "1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 . .\n"
      "1 1 1 1 1 1 1 . 1 1\n1 1 1 1 1 1 1 1 1 1\n");
  for (const std::string compiler : csp_compilers) {
    INFO(compiler);
    const auto by_time = run_program(termes_cli + " compile " + pocket + " --compiler " + compiler +
                                     " --time-limit 0.2");
    CHECK(by_time.status == 11);
    CHECK_THAT(by_time.err, Catch::Contains("time limit of 0.2 s reached"));
    const auto by_nodes = run_program(termes_cli + " compile " + pocket + " --compiler " +
                                      compiler + " --node-limit 500");
    CHECK(by_nodes.status == 11);
    CHECK_THAT(by_nodes.err, Catch::Contains("node limit of 500 reached"));
  }
}

TEST_CASE("termes compile: ordering names are listed in --help and checked",
          "[cli][csp-compilers]") {
  const auto help = run_program(termes_cli + " compile --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("closest-to-start"));
  CHECK_THAT(help.out, Catch::Contains("away-from-start"));
  const std::string developers = examples + "developers.txt";
  const auto ordered = run_program(termes_cli + " compile " + developers +
                                   " --compiler edge-csp --variable-ordering smallest-domain"
                                   " --value-ordering descending");
  CHECK(ordered.status == 0);
  const auto unknown = run_program(termes_cli + " compile " + developers +
                                   " --compiler location-csp --variable-ordering fastest");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown variable ordering 'fastest'"));
}
