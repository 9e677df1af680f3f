// The search engine (search.hpp): iterative depth-first backtracking over an explicit stack of
// choice points, with nodes restored from the kernel's trail, limits, statistics and solutions.

#include "search.hpp"

#include <algorithm>
#include <limits>

namespace csp::detail {

SearchEngine::SearchEngine(Kernel& kernel, Brancher& brancher, const SolveOptions& options,
                           std::chrono::steady_clock::time_point start_time)
    : kernel_(kernel),
      brancher_(brancher),
      options_(options),
      statistics_(kernel.statistics()),
      start_time_(start_time) {}

double SearchEngine::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

bool SearchEngine::may_open_node(SearchStatus& status) const {
  if (statistics_.nodes >= options_.limits.nodes) {
    status = SearchStatus::node_limit;
    return false;
  }
  if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed)) {
    status = SearchStatus::cancelled;
    return false;
  }
  // The clock is read every 64 nodes: cheap, and a node is short.
  if (statistics_.nodes % 64 != 0) return true;
  if (options_.limits.seconds != std::numeric_limits<double>::infinity() &&
      elapsed_seconds() >= options_.limits.seconds) {
    status = SearchStatus::time_limit;
    return false;
  }
  if (options_.should_stop && options_.should_stop()) {
    status = SearchStatus::stopped_by_callback;
    return false;
  }
  return true;
}

// Depth-first search as a loop. Invariant at the top: either the current node is consistent
// (propagation succeeded) and is expanded, or it failed / was a solution and the search goes
// back to the newest choice point with an untried alternative.
void SearchEngine::run(SolveResult& result) {
  SearchStatus status = SearchStatus::exhausted;
  if (options_.limits.solutions == 0) {
    result.status = SearchStatus::solution_limit;
    return;
  }
  if (!may_open_node(status)) {
    result.status = status;
    return;
  }
  ++statistics_.nodes;  // the root
  const bool arc_consistency = options_.propagation == Propagation::arc_consistency;
  kernel_.set_arcs_wake_on_any_change(arc_consistency || options_.root_arc_consistency);
  bool consistent = kernel_.propagate_root(arc_consistency || options_.root_arc_consistency);
  kernel_.set_arcs_wake_on_any_change(arc_consistency);

  while (true) {
    if (!consistent) {
      ++statistics_.failures;
    } else if (kernel_.unfixed_count() == 0) {
      if (!record_solution(result, status)) break;
    } else {
      if (!may_open_node(status)) break;
      open_choice_point();
      consistent = try_next_alternative(frames_.back());
      continue;
    }
    // Back to the newest choice point that has an untried alternative.
    while (!frames_.empty() && frames_.back().next == frames_.back().choice.alternatives) {
      kernel_.undo_to(frames_.back().trail_mark);
      brancher_.release(frames_.back().choice);
      frames_.pop_back();
    }
    if (frames_.empty()) {
      status = SearchStatus::exhausted;
      break;
    }
    if (!may_open_node(status)) break;
    kernel_.undo_to(frames_.back().trail_mark);
    ++statistics_.backtracks;
    consistent = try_next_alternative(frames_.back());
  }
  while (!frames_.empty()) {
    brancher_.release(frames_.back().choice);
    frames_.pop_back();
  }
  result.status = status;
}

// Pushes a choice point made by the brancher.
void SearchEngine::open_choice_point() {
  const std::size_t mark = kernel_.trail_mark();
  frames_.push_back({mark, brancher_.choice(), 0});
  statistics_.max_depth = std::max<std::uint64_t>(statistics_.max_depth, frames_.size());
}

// Opens the child for the next alternative of `frame` (a new node) and propagates.
bool SearchEngine::try_next_alternative(Frame& frame) {
  ++statistics_.nodes;
  if (!brancher_.commit(frame.choice, frame.next++)) {
    kernel_.discard_pending();
    return false;
  }
  return kernel_.propagate();
}

// Returns false when the search must stop after this solution (and sets `status`).
bool SearchEngine::record_solution(SolveResult& result, SearchStatus& status) {
  ++statistics_.solutions;
  const DomainView& domains = kernel_.domains();
  if (result.solutions.size() < options_.stored_solutions) {
    Solution solution(kernel_.variable_count());
    for (std::uint32_t var = 0; var < solution.size(); ++var)
      solution[var] = domains.value(Variable{var});
    result.solutions.push_back(std::move(solution));
  }
  if (options_.on_solution && !options_.on_solution(domains)) {
    status = SearchStatus::stopped_by_callback;
    return false;
  }
  if (statistics_.solutions >= options_.limits.solutions) {
    status = SearchStatus::solution_limit;
    return false;
  }
  return true;
}

}  // namespace csp::detail
