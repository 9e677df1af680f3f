// termes-bench's isolated runs (scaling/isolated_run.hpp) called directly: the compiling child
// compiles the structure the generating child made, and a failure of either child is told apart.
#include <string>

#include <catch2/catch.hpp>

#include "bfd/registry.hpp"
#include "scaling/isolated_run.hpp"
#include "termes/generators/generators.hpp"

namespace {

termes::scaling::RunRequest isolated_request(const char* compiler, termes::Family family,
                                             std::uint32_t size) {
  termes::scaling::RunRequest request;
  request.compiler = termes::builtin_compilers().find(compiler);
  REQUIRE(request.compiler != nullptr);
  request.family = family;
  request.size = size;
  request.seed = 3;
  request.time_limit_seconds = 60;
  return request;
}

}  // namespace

TEST_CASE("run_isolated: the compiling child decides the structure the generator made", "[bench]") {
  for (const termes::Family family : {termes::Family::random_buildable, termes::Family::rafts}) {
    const termes::scaling::RunRequest request = isolated_request("exact", family, 12);
    termes::GeneratorOptions options;
    options.size = request.size;
    options.seed = request.seed;
    const termes::GeneratedStructure generated = termes::generate(family, options);

    const termes::scaling::RunRecord record = termes::scaling::run_isolated(request);
    INFO(record.note);
    CHECK(record.status == (generated.witness ? termes::scaling::RunStatus::map
                                              : termes::scaling::RunStatus::unbuildable));
    CHECK(record.locations == generated.structure.location_count());
    CHECK(record.bricks == generated.structure.brick_count());
    CHECK(record.peak_rss_kb > 0);
    CHECK(record.note.empty());
  }
}

TEST_CASE("run_isolated: a generator that fails makes a crash noted as such", "[bench]") {
  // Below the family's smallest size the generator throws before it writes anything.
  const termes::scaling::RunRecord record = termes::scaling::run_isolated(isolated_request(
      "bfd", termes::Family::rafts, termes::minimum_size(termes::Family::rafts) - 1));
  CHECK(record.status == termes::scaling::RunStatus::crash);
  CHECK(record.locations == 0);
  CHECK_THAT(record.note, Catch::StartsWith("while generating the structure: the family rafts "
                                            "needs --size of at least"));
}
