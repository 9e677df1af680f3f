// bfd0: breadth-first disassembly (Sec. 6, Alg. 1) answering every connectivity question with a
// fresh breadth-first count from the start (Sec. 6, version 1). O(n) per test, O(n^2) in all.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "bfd/disassembly.hpp"
#include "termes/compilers/compiler.hpp"

namespace termes::bfd {

// Removing v keeps the unremoved part connected iff a breadth-first search from the start that
// avoids v reaches all other unremoved locations. Keeps no state about the removals, so it also
// serves searches that undo removals (DisassemblyState::restore_last) without being told.
// The search is written out here rather than run by boost::breadth_first_visit over the grid
// layer's LocationGraph: it is the whole of bfd0's time, and the generic graph, with its filters
// and edge iterators, made bfd0 1.15-1.3 times slower (docs/results.md, "The redesign of the
// house").
class BreadthFirstConnectivity {
 public:
  explicit BreadthFirstConnectivity(const DisassemblyState& state);
  bool unremoved_part_connected();
  bool keeps_connected(const RemovalNeighbourhood& candidate);
  void on_removed(const RemovalNeighbourhood&) {}
  void add_statistics(CompileStatistics& statistics) const;

 private:
  // The number of unremoved locations reachable from the start along traversable steps that
  // avoid `excluded` (no_index: avoid nothing).
  std::size_t count_reachable(Index excluded);

  const DisassemblyState& state_;
  std::vector<std::uint8_t> reached_;  // per cell; all 0 between searches
  std::vector<Index> queue_;           // the reached locations of the last search, in order
  std::uint64_t searches_ = 0;
  std::uint64_t vertices_visited_ = 0;
};

// "bfd0" in the registry.
std::unique_ptr<Compiler> make_bfd0_compiler();

}  // namespace termes::bfd
