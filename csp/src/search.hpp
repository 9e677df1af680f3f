#pragma once
// Internal: the search engine of csp::Solver - iterative depth-first search over an explicit
// stack of choice points (no recursion, so a search 10^6 decisions deep needs no call stack),
// with limits, statistics and solution handling. It asks a Brancher how to split a node and
// the Kernel to propagate and to restore a node from the trail; it never touches domains itself.

#include <chrono>
#include <cstdint>
#include <vector>

#include "brancher.hpp"
#include "kernel.hpp"

namespace csp::detail {

class SearchEngine {
 public:
  /// `kernel` is reset and its ordering started; the engine does not own its arguments.
  SearchEngine(Kernel& kernel, Brancher& brancher, const SolveOptions& options,
               std::chrono::steady_clock::time_point start_time);

  /// Explores the tree from the root; sets result.status and stores solutions. The kernel's
  /// statistics hold the counts afterwards. The trail is not undone (the caller does it).
  void run(SolveResult& result);

 private:
  // A choice point: the brancher's choice, the trail mark of its node and the next alternative.
  struct Frame {
    std::size_t trail_mark;
    Choice choice;
    std::uint32_t next;
  };

  bool may_open_node(SearchStatus& status) const;
  void open_choice_point();
  bool try_next_alternative(Frame& frame);
  bool record_solution(SolveResult& result, SearchStatus& status);
  double elapsed_seconds() const;

  Kernel& kernel_;
  Brancher& brancher_;
  const SolveOptions& options_;
  Statistics& statistics_;
  std::chrono::steady_clock::time_point start_time_;
  std::vector<Frame> frames_;
};

}  // namespace csp::detail
