#pragma once
// Internal: the runtime of csp::Solver - domains, trail, propagation queues and the search loop.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "binary_network.hpp"
#include "csp/solver.hpp"
#include "domain_store.hpp"

namespace csp::detail {

/// A FIFO of indices below a capacity fixed by reset() (a ring buffer). The caller guarantees
/// that an index is queued at most once at a time (with a flag, or because it cannot recur).
class IndexQueue {
 public:
  void reset(std::size_t capacity) {
    buffer_.assign(capacity == 0 ? 1 : capacity, 0);
    head_ = 0;
    count_ = 0;
  }
  bool empty() const { return count_ == 0; }
  void push(std::uint32_t index) {
    std::size_t tail = head_ + count_;
    if (tail >= buffer_.size()) {
      tail -= buffer_.size();
    }
    buffer_[tail] = index;
    ++count_;
  }
  std::uint32_t pop() {
    const std::uint32_t index = buffer_[head_];
    if (++head_ == buffer_.size()) {
      head_ = 0;
    }
    --count_;
    return index;
  }

 private:
  std::vector<std::uint32_t> buffer_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

/// For each variable, the list of items (constraint or propagator indices) watching it
/// (compressed sparse rows; an item appears once per variable even if repeated in its scope).
class WatchLists {
 public:
  void build(std::uint32_t variable_count,
             const std::vector<std::pair<std::uint32_t, std::uint32_t>>& variable_item_pairs);
  std::span<const std::uint32_t> of(std::uint32_t var) const {
    return {items_.data() + begin_[var], items_.data() + begin_[var + 1]};
  }

 private:
  std::vector<std::uint32_t> begin_;
  std::vector<std::uint32_t> items_;
};

class Engine {
 public:
  // `check` is asked between the building steps (see BuildCheck).
  Engine(Model& model, const BuildCheck& check);

  SolveResult solve(const SolveOptions& options);

  // Domain reductions, used by csp::Pruner and by the search; each returns false on a wipe-out.
  bool remove_value(std::uint32_t var, Value v);
  bool assign_value(std::uint32_t var, Value v);
  bool remove_values_below(std::uint32_t var, Value lowest_kept);
  bool remove_values_above(std::uint32_t var, Value highest_kept);
  void check_variable(Variable x, const char* operation) const;

 private:
  // One undoable change, 16 bytes: either a domain word (payload = the old word, slot = its
  // position; the old size is recomputed from the words) or, with partial_undo_flag set in
  // `slot`, an accepted PartialConstraint::on_assign (payload = the value, slot = the index).
  struct TrailEntry {
    std::uint64_t payload;
    std::uint32_t var;
    std::uint32_t slot;
  };
  static constexpr std::uint32_t partial_undo_flag = std::uint32_t{1} << 31;
  static constexpr std::uint32_t no_variable = UINT32_MAX;

  // A choice point. Its alternatives are numbered [next, end): for binary branching 0 (x = value)
  // and 1 (x != value); for d-way branching indices into value_stack_ (x = value_stack_[i]).
  struct Frame {
    std::size_t trail_mark;
    std::uint32_t var;
    std::uint32_t next;
    std::uint32_t end;
    std::uint32_t first_value;  // d-way: this frame's values start here in value_stack_
    Value value;                // binary: the value of the alternative x = value
  };

  // ---- propagation.cpp ----
  bool narrow_word(std::uint32_t var, std::uint32_t slot, std::uint64_t kept);
  bool keep_bit_range(std::uint32_t var, std::int64_t first_bit, std::int64_t end_bit);
  bool on_domain_reduced(std::uint32_t var, std::uint32_t old_size, std::uint32_t new_size);
  void enqueue_arcs_from(std::uint32_t var);
  void wake_propagators(std::span<const std::uint32_t> propagators);
  bool revise(const Arc& arc);
  bool revise_with_table(const Arc& arc);
  bool revise_with_predicates(const Arc& arc);
  bool notify_partial_constraints(std::uint32_t var);
  bool propagate();
  void clear_queues();
  void undo_to(std::size_t mark);
  void enqueue_root_events(bool all_arcs);

  // ---- search.cpp ----
  void reset_state(const SolveOptions& options);
  void search(const SolveOptions& options, SolveResult& result);
  bool may_open_node(const SolveOptions& options, SearchStatus& status) const;
  void open_choice_point(const SolveOptions& options);
  bool try_next_alternative(Frame& frame, Branching branching);
  Value first_value(std::uint32_t var, const SolveOptions& options);
  void append_ordered_values(std::uint32_t var, const SolveOptions& options);
  void order_least_constraining(std::uint32_t var, std::span<Value> values);
  bool global_constraints_hold();
  bool record_solution(const SolveOptions& options, SolveResult& result, SearchStatus& status);
  double elapsed_seconds() const;

  Model& model_;
  DomainStore initial_;  // the declared domains after unary constraints
  BinaryNetwork network_;
  std::vector<PartialConstraint*> partials_;
  std::vector<Propagator*> propagators_;
  WatchLists partial_watch_;
  WatchLists propagators_on_fix_;
  WatchLists propagators_on_change_;

  // Runtime state of the current solve.
  std::vector<std::uint64_t> words_;  // current domains (same layout as initial_.words)
  std::vector<std::uint32_t> sizes_;
  DomainView view_;
  std::vector<TrailEntry> trail_;
  IndexQueue arc_queue_;
  std::vector<std::uint8_t> arc_queued_;
  IndexQueue fix_queue_;  // fixed variables whose partial constraints are not yet told
  IndexQueue propagator_queue_;
  std::vector<std::uint8_t> propagator_queued_;
  std::uint32_t unfixed_count_ = 0;  // variables with domain size >= 2
  bool failed_ = false;              // a wipe-out happened during the current propagation
  bool wake_arcs_on_any_change_ = false;  // AC-3 (true) or forward checking (false)
  std::uint32_t revision_source_ = no_variable;  // source of the arc being revised
  std::unique_ptr<VariableOrdering> builtin_ordering_;
  VariableOrdering* ordering_ = nullptr;
  std::vector<Frame> frames_;
  std::vector<Value> value_stack_;
  std::vector<std::uint64_t> union_scratch_;
  std::vector<std::uint64_t> cost_scratch_;
  Statistics statistics_;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace csp::detail
