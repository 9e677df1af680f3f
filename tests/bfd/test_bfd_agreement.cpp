// bfd0, bfd and bfd-planar make the same decisions (Sec. 6): on every generator family and on
// random structures they return identical maps, or all get stuck at the same point with the same
// report. Every map is checked by the shared validator.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "bfd_variants.hpp"
#include "support/random_structure.hpp"
#include "termes/generators/generators.hpp"
#include "termes/model/random.hpp"

using namespace termes;
using namespace termes::bfd;
using namespace termes::bfd::testing;

namespace {

struct Tally {
  int maps = 0, undecided = 0;
};

// Runs the three compilers and the three connectivity tests in the loop on s, requires identical
// results, and counts the outcome.
void require_identical(const Structure& s, Tally& tally) {
  const CompileResult result = compile_with_every_bfd(s);
  const Run run = disassemble_with_every_test(s);
  REQUIRE((run.end == DisassemblyEnd::complete) == result.map.has_value());
  (result.map ? tally.maps : tally.undecided) += 1;
}

}  // namespace

TEST_CASE("the three BFD variants agree on every generator family", "[bfd][agreement]") {
  for (const Family family : all_families) {
    Tally tally;
    for (const std::uint32_t size : {2u, 3u, 5u, 8u, 13u, 21u})
      for (std::uint64_t seed = 1; seed <= 4; ++seed)
        // (Not max_height 3: generate(random-unbuildable, size 5, seed 2 or 3, max_height 3)
        // does not return at the time of writing.)
        for (const Height max_height : {4u, 7u}) {
          if (size < minimum_size(family)) continue;
          const GeneratedStructure g = generate(family, {size, seed, max_height});
          require_identical(g.structure, tally);
        }
    INFO("family " << to_string(family));
    CHECK(tally.maps + tally.undecided > 0);
    if (family == Family::flat) CHECK(tally.undecided == 0);
    if (family == Family::random_unbuildable || family == Family::rafts) CHECK(tally.maps == 0);
  }
}

TEST_CASE("the three BFD variants agree on random structures", "[bfd][agreement]") {
  Random random(20240605);
  Tally tally;
  struct Regime {
    Height max_height;
    unsigned holes_percent;
    unsigned max_exits;
  };
  // Heights 1..2 are always traversable (holes shape the graph), 1..3 and 1..4 add steep edges.
  for (const Regime regime : {Regime{1, 0, 1}, Regime{2, 15, 1}, Regime{2, 5, 3}, Regime{3, 0, 1},
                              Regime{3, 10, 2}, Regime{4, 5, 1}})
    for (int k = 0; k < 150; ++k) {
      const auto rows = static_cast<std::uint32_t>(random.between(1, 9));
      const auto cols = static_cast<std::uint32_t>(random.between(2, 9));
      require_identical(random_structure(random, rows, cols, regime.max_height,
                                         regime.holes_percent, regime.max_exits),
                        tally);
    }
  // Both outcomes occur, so both paths are compared.
  CHECK(tally.maps > 50);
  CHECK(tally.undecided > 50);
}

TEST_CASE("the three BFD variants agree on structures with two or three possible exits",
          "[bfd][agreement][exits]") {
  Random random(77);
  Tally tally;
  for (int k = 0; k < 3000; ++k) {
    const auto rows = static_cast<std::uint32_t>(random.between(3, 5));
    const auto cols = static_cast<std::uint32_t>(random.between(3, 6));
    require_identical(termes::testing::random_structure_with_several_exits(random, rows, cols, 5),
                      tally);
  }
  CHECK(tally.maps > 20);
  CHECK(tally.undecided > 20);
}

TEST_CASE("random smooth terrains of moderate size: identical maps", "[bfd][agreement]") {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const GeneratedStructure g = generate(Family::random_buildable, {40, seed, 5});
    require_identical(g.structure, tally);
  }
  CHECK(tally.maps + tally.undecided == 6);
}

TEST_CASE("the registry lists the BFD family in order after exact's place", "[bfd]") {
  std::vector<std::string> bfd_names;
  for (const std::string& name : builtin_compilers().names())
    if (name.rfind("bfd", 0) == 0) bfd_names.push_back(name);
  CHECK(bfd_names == std::vector<std::string>{"bfd-planar", "bfd", "bfd0"});
  for (const std::string& name : bfd_names) {
    const Compiler* c = builtin_compilers().find(name);
    CHECK(c->name() == name);
    CHECK_FALSE(c->is_complete());
    CHECK(c->description().find("Sec. 6") != std::string::npos);
  }
}

TEST_CASE("exhaustive 3 x 3, heights 1..3, start (0,0), exit (2,2): the variants agree",
          "[bfd][agreement][exhaustive]") {
  // All 3^9 height assignments. Counts by outcome, for Alg. 1 (retry on rediscovery) and for the
  // put-back variant (after every removal); docs/compilers.md quotes them.
  int disconnected = 0, maps = 0, stuck = 0, stuck_but_put_back_solves = 0;
  Tally tally;
  for (int code = 0; code < 19683; ++code) {
    Structure s(3, 3);
    for (int i = 0, c = code; i < 9; ++i, c /= 3) s.set_height(static_cast<Index>(i), 1 + c % 3);
    s.set_start(0);
    s.add_exit(8);
    require_identical(s, tally);
    const CompileOptions options;
    StopCondition stop(options);
    DisassemblyState state(s), patient_state(s);
    FifoFrontier frontier, patient_frontier;
    PlanarFaceConnectivity planar(state), patient_planar(patient_state);
    const DisassemblyEnd end = disassemble(state, frontier, planar, stop).end;
    const DisassemblyEnd patient_end = disassemble(patient_state, patient_frontier, patient_planar,
                                                   stop, {RetryPolicy::after_every_removal})
                                           .end;
    if (end == DisassemblyEnd::disconnected) {
      ++disconnected;
      CHECK(patient_end == DisassemblyEnd::disconnected);
    } else if (end == DisassemblyEnd::complete) {
      ++maps;
      CHECK(patient_end == DisassemblyEnd::complete);  // on 3 x 3, put-back never does worse
    } else {
      ++stuck;
      if (patient_end == DisassemblyEnd::complete) {
        ++stuck_but_put_back_solves;
        CHECK(validate_map(s, patient_state.map()).valid());
      }
    }
  }
  CHECK(disconnected == 7182);
  CHECK(maps == 5033);
  CHECK(stuck == 7468);
  CHECK(stuck_but_put_back_solves == 152);
  CHECK(tally.maps == maps);
}
