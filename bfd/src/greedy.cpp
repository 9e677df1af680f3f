#include "bfd/greedy.hpp"

#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>

#include "bfd/disassembly.hpp"
#include "bfd/planar.hpp"
#include "bfd/removal_search.hpp"  // distances_from_start

namespace termes::bfd {

const char* to_string(GreedyPolicy policy) {
  switch (policy) {
    case GreedyPolicy::breadth_first:
      return "breadth-first (Alg. 1)";
    case GreedyPolicy::patient_fifo:
      return "patient FIFO";
    case GreedyPolicy::farthest_from_start:
      return "farthest from the start first";
  }
  return "?";
}

namespace {

// Candidates farthest from the start first (breadth-first distance along traversable steps),
// first come first served among equals. Removing the far side first keeps the unremoved part
// compact around the start, which is what must stay connected. The exits come before
// everything: an exit must be removed before each of its neighbours, and moving the exits to
// the front of a valid order keeps it valid (docs/compilers.md, "Exits first"); an exit near
// the start that waited its turn by distance would block its neighbours and, with several
// exits, made this policy fail on 42% of the buildable 5 x 5 structures of the study.
class FarthestFromStartFrontier {
 public:
  explicit FarthestFromStartFrontier(const Structure& s) : distance_(distances_from_start(s)) {
    for (const Index e : s.exits()) distance_[e] = std::numeric_limits<std::uint32_t>::max();
  }
  void push(Index v) { heap_.push({distance_[v], -static_cast<std::int64_t>(pushed_++), v}); }
  Index pop() {
    const Index v = heap_.top().location;
    heap_.pop();
    return v;
  }
  bool empty() const { return heap_.empty(); }

 private:
  struct Entry {
    std::uint32_t distance;
    std::int64_t order;  // negated push count: earlier pushes first among equal distances
    Index location;
    bool operator<(const Entry& other) const {
      return distance != other.distance ? distance < other.distance : order < other.order;
    }
  };
  std::vector<std::uint32_t> distance_;
  std::priority_queue<Entry> heap_;
  std::uint64_t pushed_ = 0;
};

}  // namespace

CompileResult greedy_disassembly(const Structure& structure, const CompileOptions& options,
                                 GreedyPolicy policy, std::vector<Index>* removal_order) {
  switch (policy) {
    case GreedyPolicy::breadth_first:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {}, FifoFrontier{}, removal_order);
    case GreedyPolicy::patient_fifo:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal}, FifoFrontier{}, removal_order);
    case GreedyPolicy::farthest_from_start:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal},
          FarthestFromStartFrontier(structure), removal_order);
  }
  throw std::invalid_argument("unknown greedy policy");
}

}  // namespace termes::bfd
