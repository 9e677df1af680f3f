#pragma once
// Internal: the propagation kernel of csp::Solver - domains, trail, event queues, the binary
// arcs (forward checking and AC-3) and the propagators, run to a fixpoint. It knows nothing of
// search: the search engine (search.hpp) and the branchers (brancher.hpp) drive it through the
// domain reductions, propagate(), trail_mark() and undo_to().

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
    if (tail >= buffer_.size()) tail -= buffer_.size();
    buffer_[tail] = index;
    ++count_;
  }
  std::uint32_t pop() {
    const std::uint32_t index = buffer_[head_];
    if (++head_ == buffer_.size()) head_ = 0;
    --count_;
    return index;
  }

 private:
  std::vector<std::uint32_t> buffer_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

/// For each variable, the list of items (propagator indices) watching it (compressed sparse
/// rows; an item appears once per variable even if repeated in its scope).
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

class Kernel {
 public:
  // `check` is asked between the building steps (see BuildCheck).
  Kernel(Model& model, const BuildCheck& check);

  // ---- Start of a solve ----
  /// Restores the initial domains and empties the trail, the queues and the statistics;
  /// `ordering` is told every later change of a domain size.
  void reset(VariableOrdering& ordering);
  /// Queues the events that exist before any decision (already fixed variables, every
  /// propagator, with `all_arcs` every arc) and runs them to the fixpoint; false on failure.
  bool propagate_root(bool all_arcs);
  /// AC-3 (true) or forward checking (false) from now on.
  void set_arcs_wake_on_any_change(bool on_any_change) { wake_arcs_on_any_change_ = on_any_change; }

  // ---- Domains ----
  const Model& model() const { return model_; }
  const DomainView& domains() const { return view_; }
  const DomainStore& initial() const { return initial_; }
  const BinaryNetwork& network() const { return network_; }
  std::uint32_t variable_count() const { return initial_.variable_count(); }
  std::uint32_t size(std::uint32_t var) const { return sizes_[var]; }
  std::uint64_t word(std::uint32_t slot) const { return words_[slot]; }
  std::uint32_t unfixed_count() const { return unfixed_count_; }

  // Domain reductions, used by csp::Pruner and by the branchers; each returns false on a
  // wipe-out (the queued work must then be dropped with discard_pending or by propagate()).
  bool remove_value(std::uint32_t var, Value v);
  bool assign_value(std::uint32_t var, Value v);
  bool remove_values_below(std::uint32_t var, Value lowest_kept);
  bool remove_values_above(std::uint32_t var, Value highest_kept);
  void check_variable(Variable x, const char* operation) const;

  // ---- Propagation and backtracking ----
  /// Runs the queued work to the fixpoint; false (queues emptied) when something failed.
  bool propagate();
  /// Drops the queued work after a failed reduction outside propagate().
  void discard_pending() { clear_queues(); }
  std::size_t trail_mark() const { return trail_.size(); }
  /// Undoes the trail down to `mark`, newest first (domains and propagators' undo tokens).
  void undo_to(std::size_t mark);

  Statistics& statistics() { return statistics_; }

  // For csp::Pruner.
  void save_for_undo(std::uint32_t propagator, std::uint64_t token);

 private:
  // One undoable change, 16 bytes: either a domain word (payload = the old word, slot = its
  // position; the old size is recomputed from the words) or, with slot == undo_token_slot, a
  // propagator's undo token (payload = the token, var = the propagator's index).
  struct TrailEntry {
    std::uint64_t payload;
    std::uint32_t var;
    std::uint32_t slot;
  };
  static constexpr std::uint32_t undo_token_slot = UINT32_MAX;
  static constexpr std::uint32_t no_variable = UINT32_MAX;
  static constexpr std::uint32_t no_propagator = UINT32_MAX;

  bool narrow_word(std::uint32_t var, std::uint32_t slot, std::uint64_t kept);
  bool keep_bit_range(std::uint32_t var, std::int64_t first_bit, std::int64_t end_bit);
  bool on_domain_reduced(std::uint32_t var, std::uint32_t old_size, std::uint32_t new_size);
  void enqueue_arcs_from(std::uint32_t var);
  void wake(std::uint32_t propagator);
  void tell_fixed(std::uint32_t var, std::span<const std::uint32_t> propagators);
  bool revise(const Arc& arc);
  bool revise_with_table(const Arc& arc);
  bool revise_with_predicates(const Arc& arc);
  bool run_propagator(std::uint32_t index);
  void clear_queues();

  Model& model_;
  DomainStore initial_;  // the declared domains after unary constraints
  BinaryNetwork network_;
  std::vector<Propagator*> propagators_;
  WatchLists propagators_on_fix_;
  WatchLists propagators_on_change_;
  std::vector<std::uint32_t> propagators_on_complete_;

  // Runtime state of the current solve.
  std::vector<std::uint64_t> words_;  // current domains (same layout as initial_.words)
  std::vector<std::uint32_t> sizes_;
  DomainView view_;
  std::vector<TrailEntry> trail_;
  IndexQueue arc_queue_;
  std::vector<std::uint8_t> arc_queued_;
  IndexQueue propagator_queue_;
  IndexQueue complete_queue_;  // on_complete propagators: run when all else is at its fixpoint
  std::vector<std::uint8_t> propagator_queued_;
  // Per propagator: the variables of its scope fixed since its last run (Pruner::next_fixed).
  std::vector<std::vector<std::uint32_t>> newly_fixed_;
  std::uint32_t running_ = no_propagator;  // the propagator inside propagate(), if any
  bool running_woke_itself_ = false;
  std::uint32_t unfixed_count_ = 0;       // variables with domain size >= 2
  bool failed_ = false;                   // a wipe-out happened during the current propagation
  bool wake_arcs_on_any_change_ = false;  // AC-3 (true) or forward checking (false)
  std::uint32_t revision_source_ = no_variable;  // source of the arc being revised
  VariableOrdering* ordering_ = nullptr;
  std::vector<std::uint64_t> union_scratch_;
  Statistics statistics_;
};

}  // namespace csp::detail
