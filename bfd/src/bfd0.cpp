// bfd0 (Sec. 6, version 1): Alg. 1 with a breadth-first count from the start at every test.
#include "bfd/bfd0.hpp"

namespace termes::bfd {

BreadthFirstConnectivity::BreadthFirstConnectivity(const DisassemblyState& state)
    : state_(state), reached_(state.structure().cell_count(), 0) {}

std::size_t BreadthFirstConnectivity::count_reachable(Index excluded) {
  const Structure& structure = state_.structure();
  const GridNeighbours& grid = state_.grid();
  // The excluded location is marked as reached up front, so the loop never enters it.
  if (excluded != no_index) reached_[excluded] = 1;
  queue_.assign(1, structure.start());
  reached_[structure.start()] = 1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const Index v = queue_[head];
    for (const Index w : grid(v))
      if (w != no_index && !reached_[w] && state_.is_unremoved_location(w) &&
          structure.traversable(v, w)) {
        reached_[w] = 1;
        queue_.push_back(w);
      }
  }
  for (const Index v : queue_) reached_[v] = 0;
  if (excluded != no_index) reached_[excluded] = 0;
  return queue_.size();
}

bool BreadthFirstConnectivity::unremoved_part_connected() {
  return state_.is_unremoved_location(state_.structure().start()) &&
         count_reachable(no_index) == state_.remaining();
}

bool BreadthFirstConnectivity::keeps_connected(const RemovalNeighbourhood& candidate) {
  const std::size_t reached = count_reachable(candidate.location);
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
