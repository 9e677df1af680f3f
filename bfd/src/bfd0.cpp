// bfd0 (Sec. 6, version 1): Alg. 1 with a breadth-first count from the start at every test.
#include "bfd/bfd0.hpp"

namespace termes::bfd {

BreadthFirstConnectivity::BreadthFirstConnectivity(const DisassemblyState& state)
    : state_(state), searcher_(state.structure().cell_count()) {}

bool BreadthFirstConnectivity::unremoved_part_connected() {
  const Index start = state_.structure().start();
  return state_.is_unremoved_location(start) &&
         searcher_.search(unremoved_traversable_graph(state_), start) == state_.remaining();
}

bool BreadthFirstConnectivity::keeps_connected(const RemovalNeighbourhood& candidate) {
  const std::size_t reached = searcher_.search(
      unremoved_traversable_graph(state_, candidate.location), state_.structure().start());
  ++searches_;
  vertices_visited_ += reached;
  return reached + 1 == state_.remaining();
}

void BreadthFirstConnectivity::add_statistics(CompileStatistics& statistics) const {
  statistics.extra.emplace_back("breadth_first_searches", static_cast<double>(searches_));
  statistics.extra.emplace_back("vertices_visited", static_cast<double>(vertices_visited_));
}

std::unique_ptr<Compiler> make_bfd0_compiler() {
  return std::make_unique<BreadthFirstDisassemblyCompiler<BreadthFirstConnectivity>>(
      "bfd0",
      "breadth-first disassembly (Sec. 6, Alg. 1), a breadth-first count at every test; "
      "O(n^2), incomplete");
}

}  // namespace termes::bfd
