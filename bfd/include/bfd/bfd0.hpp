// bfd0: breadth-first disassembly (Sec. 6, Alg. 1) answering every connectivity question with a
// fresh breadth-first count from the start (Sec. 6, version 1). O(n) per test, O(n^2) in all.
#pragma once

#include <cstdint>
#include <memory>

#include "bfd/disassembly.hpp"
#include "bfd/unremoved_graph.hpp"
#include "termes/compilers/compiler.hpp"

namespace termes::bfd {

// Removing v keeps the unremoved part connected iff a breadth-first search from the start that
// avoids v reaches all other unremoved locations. Keeps no state about the removals, so it also
// serves searches that undo removals (DisassemblyState::restore_last) without being told.
class BreadthFirstConnectivity {
 public:
  explicit BreadthFirstConnectivity(const DisassemblyState& state);
  bool unremoved_part_connected();
  bool keeps_connected(const RemovalNeighbourhood& candidate);
  void on_removed(const RemovalNeighbourhood&) {}
  void add_statistics(CompileStatistics& statistics) const;

 private:
  const DisassemblyState& state_;
  BreadthFirstSearcher searcher_;
  std::uint64_t searches_ = 0;
  std::uint64_t vertices_visited_ = 0;
};

// "bfd0" in the registry.
std::unique_ptr<Compiler> make_bfd0_compiler();

}  // namespace termes::bfd
