// The propagation kernel (kernel.hpp): trailed domain reductions, forward checking and AC-3 on
// the binary arcs, and the propagators, run to a fixpoint.

#include "kernel.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <string>

#include "csp/constraints.hpp"

namespace csp::detail {

void WatchLists::build(
    std::uint32_t variable_count,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& variable_item_pairs) {
  // Compressed rows by a counting sort (linear in the pairs: a partial constraint over 10^6
  // variables makes 10^6 pairs). The pairs come in ascending item order, so each row is sorted
  // and a repeated item is next to itself.
  begin_.assign(variable_count + std::size_t{1}, 0);
  for (const auto& [var, item] : variable_item_pairs) ++begin_[var + 1];
  std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
  std::vector<std::uint32_t> slot(begin_.begin(), begin_.end() - 1);
  std::vector<std::uint32_t> rows(variable_item_pairs.size());
  for (const auto& [var, item] : variable_item_pairs)
    if (slot[var] == begin_[var] || rows[slot[var] - 1] != item) rows[slot[var]++] = item;
  // Close the gaps left by repeated items.
  items_.clear();
  items_.reserve(rows.size());
  std::uint32_t row_begin = 0;
  for (std::uint32_t var = 0; var < variable_count; ++var) {
    const std::uint32_t end = slot[var];
    row_begin = static_cast<std::uint32_t>(items_.size());
    items_.insert(items_.end(), rows.begin() + begin_[var], rows.begin() + end);
    begin_[var] = row_begin;
  }
  begin_[variable_count] = static_cast<std::uint32_t>(items_.size());
}

namespace {

DomainStore initial_domains(const Model& model) {
  DomainStore store = DomainStore::from_model(model);
  apply_unary_constraints(model, store);
  return store;
}

// (variable, propagator) pairs of the propagators woken by `wake`, in ascending propagator order.
std::vector<std::pair<std::uint32_t, std::uint32_t>> scope_pairs(
    const std::vector<std::unique_ptr<Propagator>>& propagators, PropagatorWake wake) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t index = 0; index < propagators.size(); ++index) {
    if (propagators[index]->wake() == wake)
      for (const Variable x : propagators[index]->scope()) pairs.emplace_back(x.index, index);
  }
  return pairs;
}

}  // namespace

Kernel::Kernel(Model& model, const BuildCheck& check)
    : model_(model),
      initial_(initial_domains(model)),
      network_(model, initial_, check),
      words_(initial_.words),
      sizes_(initial_.sizes),
      view_(words_, initial_.word_begin, sizes_, initial_.base) {
  for (const auto& propagator : model.propagators()) {
    if (propagator->wake() == PropagatorWake::on_complete)
      propagators_on_complete_.push_back(static_cast<std::uint32_t>(propagators_.size()));
    propagators_.push_back(propagator.get());
  }
  check();
  const std::uint32_t count = initial_.variable_count();
  propagators_on_fix_.build(count, scope_pairs(model.propagators(), PropagatorWake::on_fix));
  propagators_on_change_.build(count,
                               scope_pairs(model.propagators(), PropagatorWake::on_domain_change));
  arc_queued_.assign(network_.arc_count(), 0);
  propagator_queued_.assign(propagators_.size(), 0);
  newly_fixed_.resize(propagators_.size());
}

void Kernel::check_variable(Variable x, const char* operation) const {
  if (x.index >= initial_.variable_count()) {
    throw std::invalid_argument(std::string("csp::Pruner::") + operation + ": variable index " +
                                std::to_string(x.index) + " is not in the model (" +
                                std::to_string(initial_.variable_count()) + " variables)");
  }
}

void Kernel::reset(VariableOrdering& ordering) {
  ordering_ = &ordering;
  std::copy(initial_.words.begin(), initial_.words.end(), words_.begin());
  std::copy(initial_.sizes.begin(), initial_.sizes.end(), sizes_.begin());
  unfixed_count_ = static_cast<std::uint32_t>(
      std::count_if(sizes_.begin(), sizes_.end(), [](std::uint32_t size) { return size >= 2; }));
  trail_.clear();
  arc_queue_.reset(network_.arc_count());
  propagator_queue_.reset(propagators_.size());
  complete_queue_.reset(propagators_on_complete_.size());
  std::fill(arc_queued_.begin(), arc_queued_.end(), 0);
  std::fill(propagator_queued_.begin(), propagator_queued_.end(), 0);
  for (std::vector<std::uint32_t>& fixed : newly_fixed_) fixed.clear();
  running_ = no_propagator;
  failed_ = false;
  wake_arcs_on_any_change_ = false;
  revision_source_ = no_variable;
  statistics_ = {};
}

// ---- Trailed domain reductions ----

// The single place where a domain shrinks: keeps the bits of `kept` in word `slot` of `var`,
// records the old word on the trail and raises the events of the change.
bool Kernel::narrow_word(std::uint32_t var, std::uint32_t slot, std::uint64_t kept) {
  std::uint64_t& word = words_[slot];
  const std::uint64_t removed = word & ~kept;
  if (removed == 0) return true;
  const std::uint32_t old_size = sizes_[var];
  const std::uint32_t new_size = old_size - count_bits(removed);
  trail_.push_back({word, var, slot});
  word &= kept;
  sizes_[var] = new_size;
  return on_domain_reduced(var, old_size, new_size);
}

bool Kernel::on_domain_reduced(std::uint32_t var, std::uint32_t old_size, std::uint32_t new_size) {
  if (new_size == 0) {
    if (old_size >= 2) --unfixed_count_;
    failed_ = true;
    return false;
  }
  ordering_->domain_size_changed(view_, Variable{var}, old_size, new_size);
  const bool fixed = new_size == 1;
  if (fixed || wake_arcs_on_any_change_) enqueue_arcs_from(var);
  if (fixed) {
    tell_fixed(var, propagators_on_fix_.of(var));
    tell_fixed(var, propagators_on_change_.of(var));
    if (--unfixed_count_ == 0) {
      for (const std::uint32_t index : propagators_on_complete_) {
        propagator_queued_[index] = 1;
        complete_queue_.push(index);
      }
    }
  } else {
    for (const std::uint32_t index : propagators_on_change_.of(var)) wake(index);
  }
  return true;
}

bool Kernel::remove_value(std::uint32_t var, Value v) {
  const std::uint32_t bit = initial_.bit_of(var, v);
  if (bit == DomainStore::absent) return true;
  const std::uint32_t slot = initial_.word_begin[var] + bit / 64;
  return narrow_word(var, slot, ~(std::uint64_t{1} << (bit % 64)));
}

bool Kernel::assign_value(std::uint32_t var, Value v) {
  const std::int64_t bit = std::int64_t{v} - initial_.base[var];
  return keep_bit_range(var, bit, bit + 1);
}

bool Kernel::remove_values_below(std::uint32_t var, Value lowest_kept) {
  const std::int64_t bit = std::int64_t{lowest_kept} - initial_.base[var];
  return keep_bit_range(var, bit, initial_.spans[var]);
}

bool Kernel::remove_values_above(std::uint32_t var, Value highest_kept) {
  const std::int64_t bit = std::int64_t{highest_kept} - initial_.base[var];
  return keep_bit_range(var, 0, bit + 1);
}

// Keeps only the bits in [first_bit, end_bit) (clamped to the span) of the domain of `var`.
bool Kernel::keep_bit_range(std::uint32_t var, std::int64_t first_bit, std::int64_t end_bit) {
  const std::uint32_t begin = initial_.word_begin[var];
  const std::uint32_t words = initial_.word_count(var);
  for (std::uint32_t k = 0; k < words && !failed_; ++k) {
    const std::int64_t low = std::clamp<std::int64_t>(first_bit - std::int64_t{k} * 64, 0, 64);
    const std::int64_t high = std::clamp<std::int64_t>(end_bit - std::int64_t{k} * 64, 0, 64);
    std::uint64_t kept = 0;
    if (low < high) {
      const std::uint64_t below_high =
          high == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << high) - 1;
      kept = below_high & ~((std::uint64_t{1} << low) - 1);
    }
    narrow_word(var, begin + k, kept);
  }
  return !failed_;
}

// ---- Events ----

// AC-3 (Mackworth 1977): when dom(var) shrinks, every arc (z <- var) is queued, except the one
// pointing back to the variable var was just revised against (its supports cannot have changed).
void Kernel::enqueue_arcs_from(std::uint32_t var) {
  const std::uint32_t end = network_.end_arc_from(var);
  for (std::uint32_t index = network_.first_arc_from(var); index < end; ++index) {
    if (!arc_queued_[index] && network_.arc(index).target != revision_source_) {
      arc_queued_[index] = 1;
      arc_queue_.push(index);
    }
  }
}

// A propagator woken by its own removals is queued again only if it does not report its
// fixpoint (see run_propagator).
void Kernel::wake(std::uint32_t propagator) {
  if (propagator == running_) {
    running_woke_itself_ = true;
  } else if (!propagator_queued_[propagator]) {
    propagator_queued_[propagator] = 1;
    propagator_queue_.push(propagator);
  }
}

// Records that `var` got fixed for the propagators watching it (Pruner::next_fixed), and wakes
// them.
// A propagator with news is therefore queued or running, which is what clear_queues relies on.
void Kernel::tell_fixed(std::uint32_t var, std::span<const std::uint32_t> propagators) {
  for (const std::uint32_t index : propagators) {
    newly_fixed_[index].push_back(var);
    wake(index);
  }
}

// ---- Arc revision ----

bool Kernel::revise(const Arc& arc) {
  ++statistics_.revisions;
  revision_source_ = arc.source;
  const bool consistent =
      arc.table != BinaryNetwork::no_table ? revise_with_table(arc) : revise_with_predicates(arc);
  revision_source_ = no_variable;
  return consistent;
}

// Removes from dom(target) the values without support in dom(source), with the support table.
// A fixed source (forward checking) costs one row: dom(target) &= row(value). Otherwise the
// cheaper of two equivalent computations is used: the union of the rows of the source values
// (|dom(source)| rows of the target's width), or one test per target value against dom(source)
// through the reverse table (|dom(target)| rows of the source's width).
bool Kernel::revise_with_table(const Arc& arc) {
  const std::uint32_t source = arc.source;
  const std::uint32_t target = arc.target;
  const std::uint32_t source_words = initial_.word_count(source);
  const std::uint32_t target_words = initial_.word_count(target);
  const std::uint32_t source_begin = initial_.word_begin[source];
  const std::uint32_t target_begin = initial_.word_begin[target];

  if (sizes_[source] == 1) {
    std::uint32_t k = 0;
    while (words_[source_begin + k] == 0) ++k;
    const auto bit =
        k * 64 + static_cast<std::uint32_t>(std::countr_zero(words_[source_begin + k]));
    ++statistics_.constraint_checks;
    const std::uint64_t* row = network_.support_row(arc, bit, target_words);
    for (std::uint32_t w = 0; w < target_words; ++w)
      if (!narrow_word(target, target_begin + w, row[w])) return false;
    return true;
  }

  if (std::uint64_t{sizes_[source]} * target_words <=
      std::uint64_t{sizes_[target]} * source_words) {
    union_scratch_.assign(target_words, 0);
    for (std::uint32_t k = 0; k < source_words; ++k) {
      for (std::uint64_t word = words_[source_begin + k]; word != 0; word &= word - 1) {
        const auto bit = k * 64 + static_cast<std::uint32_t>(std::countr_zero(word));
        ++statistics_.constraint_checks;
        const std::uint64_t* row = network_.support_row(arc, bit, target_words);
        for (std::uint32_t w = 0; w < target_words; ++w) union_scratch_[w] |= row[w];
      }
    }
    for (std::uint32_t w = 0; w < target_words; ++w)
      if (!narrow_word(target, target_begin + w, union_scratch_[w])) return false;
    return true;
  }

  const Arc& reverse = network_.arc(arc.reverse);
  for (std::uint32_t w = 0; w < target_words; ++w) {
    std::uint64_t kept = words_[target_begin + w];
    for (std::uint64_t word = kept; word != 0; word &= word - 1) {
      const auto bit = w * 64 + static_cast<std::uint32_t>(std::countr_zero(word));
      ++statistics_.constraint_checks;
      const std::uint64_t* row = network_.support_row(reverse, bit, source_words);
      bool supported = false;
      for (std::uint32_t k = 0; k < source_words && !supported; ++k)
        supported = (row[k] & words_[source_begin + k]) != 0;
      if (!supported) kept &= ~(std::uint64_t{1} << (bit % 64));
    }
    if (!narrow_word(target, target_begin + w, kept)) return false;
  }
  return true;
}

// The same revision by evaluating the declared constraints (pairs too large for a table).
bool Kernel::revise_with_predicates(const Arc& arc) {
  const Variable source{arc.source};
  const std::uint32_t target_begin = initial_.word_begin[arc.target];
  const std::uint32_t target_words = initial_.word_count(arc.target);
  for (std::uint32_t w = 0; w < target_words; ++w) {
    std::uint64_t kept = words_[target_begin + w];
    for (std::uint64_t word = kept; word != 0; word &= word - 1) {
      const int bit_in_word = std::countr_zero(word);
      const Value target_value =
          initial_.base[arc.target] + static_cast<Value>(w * 64) + bit_in_word;
      bool supported = false;
      view_.for_each_value(source, [&](Value source_value) {
        if (!supported) {
          ++statistics_.constraint_checks;
          supported = network_.allows(arc, source_value, target_value);
        }
      });
      if (!supported) kept &= ~(std::uint64_t{1} << bit_in_word);
    }
    if (!narrow_word(arc.target, target_begin + w, kept)) return false;
  }
  return true;
}

// ---- Propagators ----

void Kernel::save_for_undo(std::uint32_t propagator, std::uint64_t token) {
  trail_.push_back({token, propagator, undo_token_slot});
}

// Runs one propagator; false when it failed. Its news are consumed (or dropped) by the run.
bool Kernel::run_propagator(std::uint32_t index) {
  propagator_queued_[index] = 0;
  ++statistics_.propagator_runs;
  running_ = index;
  running_woke_itself_ = false;
  Pruner pruner(*this, view_, index, newly_fixed_[index]);
  const PropagationStatus status = propagators_[index]->propagate(pruner);
  running_ = no_propagator;
  statistics_.constraint_checks += pruner.handed_out_;
  newly_fixed_[index].clear();
  if (status == PropagationStatus::failed || failed_) return false;
  if (status == PropagationStatus::not_fixpoint && running_woke_itself_) wake(index);
  return true;
}

// ---- Fixpoint ----

// Runs the queued work until nothing changes or something fails. Cheap work first: arc
// revisions, then propagators in the order they were woken, and the checks of complete
// assignments last. The result (failure or the reduced domains) does not depend on this order,
// since every step only removes values.
bool Kernel::propagate() {
  while (!failed_) {
    if (!arc_queue_.empty()) {
      const std::uint32_t index = arc_queue_.pop();
      arc_queued_[index] = 0;
      if (!revise(network_.arc(index))) break;
    } else if (!propagator_queue_.empty()) {
      if (!run_propagator(propagator_queue_.pop())) break;
    } else if (!complete_queue_.empty()) {
      if (!run_propagator(complete_queue_.pop())) break;
    } else {
      return true;
    }
  }
  clear_queues();
  return false;
}

void Kernel::clear_queues() {
  while (!arc_queue_.empty()) arc_queued_[arc_queue_.pop()] = 0;
  while (!propagator_queue_.empty()) {
    const std::uint32_t index = propagator_queue_.pop();
    propagator_queued_[index] = 0;
    newly_fixed_[index].clear();  // only queued propagators have news (see tell_fixed)
  }
  while (!complete_queue_.empty()) propagator_queued_[complete_queue_.pop()] = 0;
  failed_ = false;
}

// The events that exist before any decision: already fixed variables, every propagator, and
// with AC-3 every arc.
bool Kernel::propagate_root(bool all_arcs) {
  for (std::uint32_t var = 0; var < initial_.variable_count(); ++var) {
    if (sizes_[var] == 0) {
      failed_ = true;  // a unary constraint emptied the domain
    } else if (sizes_[var] == 1) {
      if (!all_arcs) enqueue_arcs_from(var);
      tell_fixed(var, propagators_on_fix_.of(var));
      tell_fixed(var, propagators_on_change_.of(var));
    }
  }
  if (all_arcs) {
    for (std::uint32_t index = 0; index < network_.arc_count(); ++index) {
      arc_queued_[index] = 1;
      arc_queue_.push(index);
    }
  }
  for (std::uint32_t index = 0; index < propagators_.size(); ++index) {
    if (propagators_[index]->wake() != PropagatorWake::on_complete) {
      wake(index);
    } else if (unfixed_count_ == 0) {
      propagator_queued_[index] = 1;
      complete_queue_.push(index);
    }
  }
  return propagate();
}

// ---- Backtracking ----

// Undoes the trail down to `mark`, newest first. Domain restorations are reported to the
// ordering (mirroring on_domain_reduced, wipe-outs excepted); propagators get their undo calls
// with the domains as they were when the token was saved.
void Kernel::undo_to(std::size_t mark) {
  while (trail_.size() > mark) {
    const TrailEntry entry = trail_.back();
    trail_.pop_back();
    if (entry.slot == undo_token_slot) {
      propagators_[entry.var]->undo(view_, entry.payload);
      continue;
    }
    const std::uint32_t current_size = sizes_[entry.var];
    const std::uint32_t old_size = current_size + count_bits(entry.payload & ~words_[entry.slot]);
    words_[entry.slot] = entry.payload;
    sizes_[entry.var] = old_size;
    if (current_size < 2 && old_size >= 2) ++unfixed_count_;
    if (current_size != 0)
      ordering_->domain_size_changed(view_, Variable{entry.var}, current_size, old_size);
  }
}

}  // namespace csp::detail

namespace csp {

// csp::Pruner, the kernel's interface to propagators, and csp::PartialConstraint, its commonest
// user (here, so that the calls inline).

bool Pruner::remove(Variable x, Value v) {
  kernel_.check_variable(x, "remove");
  return kernel_.remove_value(x.index, v);
}

bool Pruner::assign(Variable x, Value v) {
  kernel_.check_variable(x, "assign");
  return kernel_.assign_value(x.index, v);
}

bool Pruner::remove_below(Variable x, Value lowest_kept) {
  kernel_.check_variable(x, "remove_below");
  return kernel_.remove_values_below(x.index, lowest_kept);
}

bool Pruner::remove_above(Variable x, Value highest_kept) {
  kernel_.check_variable(x, "remove_above");
  return kernel_.remove_values_above(x.index, highest_kept);
}

void Pruner::save_for_undo(std::uint64_t token) { kernel_.save_for_undo(propagator_, token); }

// A partial constraint's undo token: the variable's index in the high half, the value in the low.
PropagationStatus PartialConstraint::propagate(Pruner& pruner) {
  while (const std::optional<Variable> x = pruner.next_fixed()) {
    const Value v = pruner.domains().value(*x);
    if (!on_assign(pruner.domains(), *x, v)) return PropagationStatus::failed;
    pruner.save_for_undo(std::uint64_t{x->index} << 32 | static_cast<std::uint32_t>(v));
  }
  return PropagationStatus::fixpoint;
}

void PartialConstraint::undo(const DomainView& domains, std::uint64_t token) {
  on_unassign(domains, Variable{static_cast<std::uint32_t>(token >> 32)},
              static_cast<Value>(static_cast<std::uint32_t>(token)));
}

}  // namespace csp
