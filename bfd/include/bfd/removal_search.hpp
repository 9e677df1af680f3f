// The former complete phase of the exact compiler, now an independent cross-check in the tests and
// the completeness study: a depth-first search over removal orders
// (fact 2 of docs/compilers.md, Sec. 6.1 read both ways: a valid map exists iff some removal order from the exits
// satisfies the removal conditions of Alg. 1 at every step). See docs/compilers.md, "exact",
// for why it is sound and complete.
#pragma once

#include <cstdint>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/model/structure.hpp"

namespace termes::bfd {

struct RemovalSearchOptions {
  // Failed states are remembered (as exact sets, so that a proof stays a proof) until their
  // memory reaches this budget; beyond it the search goes on without remembering more.
  std::size_t memo_bytes = std::size_t{256} << 20;
  // Remove a leaf of the unremoved traversable graph without branching: always safe (see
  // docs/compilers.md). Off only to test that it changes no verdict.
  bool safe_leaf_moves = true;
};

enum class RemovalSearchEnd {
  found,      // `order` is a complete valid removal order
  exhausted,  // every removal order was tried (up to the proved-safe pruning): no map exists
  stopped,    // a limit or cancellation stopped the search
};

struct RemovalSearchOutcome {
  RemovalSearchEnd end = RemovalSearchEnd::stopped;
  std::vector<Index> order;       // found: exits first, the start last
  std::uint64_t nodes = 0;        // removals tried
  std::uint64_t dead_ends = 0;    // states with no removable location
  std::uint64_t memo_hits = 0;    // states recognised as already failed
  std::uint64_t safe_moves = 0;   // leaf removals taken without branching
  std::uint64_t memo_states = 0;  // failed states remembered
  std::size_t deepest = 0;        // most locations removed at once
};

// Breadth-first distance of every location from the start along traversable steps (~0u where
// unreachable): the "farthest from the start first" order of exact's greedy phase and search.
std::vector<std::uint32_t> distances_from_start(const Structure& structure);

// Searches removal orders of a well-formed structure whose exits are not neighbours and not
// between two locations (check_exits), and whose traversable graph is connected and has no cut
// vertex once the start is joined to the exits (check_connected, check_biconnected): the exact
// compiler always ran those certificates first, and without them the search can accept an
// order from a start whose only traversable neighbour is an exit. Candidates are
// tried farthest from the start first (breadth-first distance along traversable steps), ties by
// index. Node count for `stop` = removals tried.
RemovalSearchOutcome search_removal_order(const Structure& structure, StopCondition& stop,
                                          const RemovalSearchOptions& options = {});

}  // namespace termes::bfd
