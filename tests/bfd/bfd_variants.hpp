// Test helpers: run bfd0, bfd and bfd-planar (or their three connectivity tests in the one loop)
// on a structure and require that they decide identically (Sec. 6: they differ only in how they
// answer connectivity questions).
#pragma once

#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "bfd/bfd0.hpp"
#include "bfd/disassembly.hpp"
#include "bfd/planar.hpp"
#include "bfd/registry.hpp"
#include "bfd/spanning_tree_bfd.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"
#include "termes/model/validator.hpp"

namespace termes::bfd::testing {

struct Run {
  DisassemblyEnd end;
  std::vector<Index> order;
  DisassemblyOutcome outcome;
};

// Alg. 1 with the FIFO frontier and connectivity test C.
template <ConnectivityTest C>
Run disassemble_with(const Structure& s, RetryPolicy retry) {
  const CompileOptions options;
  StopCondition stop(options);
  DisassemblyState state(s);
  FifoFrontier frontier;
  C connectivity(state);
  DisassemblyOutcome outcome = disassemble(state, frontier, connectivity, stop, {retry});
  return {outcome.end, state.removal_order(), std::move(outcome)};
}

// Alg. 1 with each connectivity test; requires identical runs and returns one.
inline Run disassemble_with_every_test(const Structure& s,
                                       RetryPolicy retry = RetryPolicy::on_rediscovery) {
  INFO("structure:\n" << format_structure(s));
  const Run bfd0 = disassemble_with<BreadthFirstConnectivity>(s, retry);
  const Run tree = disassemble_with<SpanningTreeConnectivity>(s, retry);
  const Run planar = disassemble_with<PlanarFaceConnectivity>(s, retry);
  for (const Run* other : {&tree, &planar}) {
    REQUIRE(other->end == bfd0.end);
    REQUIRE(other->order == bfd0.order);
    REQUIRE(other->outcome.attempts == bfd0.outcome.attempts);
    REQUIRE(other->outcome.blocked_attempts == bfd0.outcome.blocked_attempts);
    REQUIRE(other->outcome.unreachable == bfd0.outcome.unreachable);
    REQUIRE(other->outcome.blocked_frontier.size() == bfd0.outcome.blocked_frontier.size());
    for (std::size_t k = 0; k < bfd0.outcome.blocked_frontier.size(); ++k) {
      REQUIRE(other->outcome.blocked_frontier[k].location ==
              bfd0.outcome.blocked_frontier[k].location);
      REQUIRE(other->outcome.blocked_frontier[k].when_tried ==
              bfd0.outcome.blocked_frontier[k].when_tried);
    }
  }
  return bfd0;
}

// The three registered compilers through run_compiler (which validates every map); each map is
// also checked here with the shared validator. Requires identical results and returns one.
inline CompileResult compile_with_every_bfd(const Structure& s,
                                            const CompileOptions& options = {}) {
  INFO("structure:\n" << format_structure(s));
  std::vector<CompileResult> results;
  for (const char* name : {"bfd-planar", "bfd", "bfd0"}) {
    const Compiler* compiler = builtin_compilers().find(name);
    REQUIRE(compiler != nullptr);
    REQUIRE_FALSE(compiler->is_complete());
    results.push_back(run_compiler(*compiler, s, options));
    const CompileResult& r = results.back();
    REQUIRE(r.status != CompileStatus::unbuildable);
    if (r.map) REQUIRE(validate_map(s, *r.map).valid());
  }
  for (const CompileResult& r : results) {
    REQUIRE(r.status == results[0].status);
    REQUIRE(r.map == results[0].map);
    REQUIRE(r.reason == results[0].reason);
    REQUIRE(r.highlighted == results[0].highlighted);
    REQUIRE(r.statistics.nodes == results[0].statistics.nodes);
    REQUIRE(r.statistics.failures == results[0].statistics.failures);
  }
  return results[0];
}

// Random heights 1..max_height, each cell a hole with probability holes_percent / 100, a random
// start and 1..max_exits random exits among the locations.
inline Structure random_structure(Random& random, std::uint32_t rows, std::uint32_t cols,
                                  Height max_height, unsigned holes_percent, unsigned max_exits) {
  for (;;) {
    Structure s(rows, cols);
    std::vector<Index> locations;
    for (Index i = 0; i < s.cell_count(); ++i)
      if (random.below(100) >= holes_percent) {
        s.set_height(i, static_cast<Height>(random.between(1, max_height)));
        locations.push_back(i);
      }
    const unsigned exits = 1 + static_cast<unsigned>(random.below(max_exits));
    if (locations.size() < exits + 1) continue;
    for (std::size_t k = 0; k <= exits; ++k)  // a partial shuffle: start, then the exits
      std::swap(locations[k], locations[k + random.below(locations.size() - k)]);
    s.set_start(locations[0]);
    for (unsigned k = 1; k <= exits; ++k) s.add_exit(locations[k]);
    return s;
  }
}

}  // namespace termes::bfd::testing
