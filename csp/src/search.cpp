// The search: iterative depth-first backtracking over an explicit stack of choice points, with
// state restored from the trail (engine.hpp), limits, statistics and solution handling.

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine.hpp"
#include "variable_orderings.hpp"

namespace csp::detail {

void WatchLists::build(std::uint32_t variable_count,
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

template <class Constraint>
std::vector<std::pair<std::uint32_t, std::uint32_t>> scope_pairs(
    const std::vector<std::unique_ptr<Constraint>>& constraints, bool (*selected)(const Constraint&)) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t index = 0; index < constraints.size(); ++index) {
    if (selected(*constraints[index])) {
      for (const Variable x : constraints[index]->scope()) {
        pairs.emplace_back(x.index, index);
      }
    }
  }
  return pairs;
}

}  // namespace

Engine::Engine(Model& model, const BuildCheck& check)
    : model_(model),
      initial_(initial_domains(model)),
      network_(model, initial_, check),
      words_(initial_.words),
      sizes_(initial_.sizes),
      view_(words_, initial_.word_begin, sizes_, initial_.base) {
  for (const auto& constraint : model.partial_constraints()) {
    partials_.push_back(constraint.get());
  }
  for (const auto& propagator : model.propagators()) {
    propagators_.push_back(propagator.get());
  }
  check();
  const std::uint32_t count = initial_.variable_count();
  partial_watch_.build(count, scope_pairs<PartialConstraint>(
                                  model.partial_constraints(),
                                  [](const PartialConstraint&) { return true; }));
  propagators_on_fix_.build(count, scope_pairs<Propagator>(model.propagators(), [](const Propagator& p) {
                              return p.wake() == PropagatorWake::on_fix;
                            }));
  propagators_on_change_.build(
      count, scope_pairs<Propagator>(model.propagators(), [](const Propagator& p) {
        return p.wake() == PropagatorWake::on_domain_change;
      }));
  arc_queued_.assign(network_.arc_count(), 0);
  propagator_queued_.assign(propagators_.size(), 0);
}

void Engine::check_variable(Variable x, const char* operation) const {
  if (x.index >= initial_.variable_count()) {
    throw std::invalid_argument(std::string("csp::Pruner::") + operation + ": variable index " +
                                std::to_string(x.index) + " is not in the model (" +
                                std::to_string(initial_.variable_count()) + " variables)");
  }
}

// ---- Solve ----

void Engine::reset_state(const SolveOptions& options) {
  if (options.variable_order == VariableOrder::custom) {
    if (options.custom_variable_ordering == nullptr) {
      throw std::invalid_argument("csp::Solver::solve: variable_order is custom but "
                                  "custom_variable_ordering is null");
    }
    ordering_ = options.custom_variable_ordering;
  } else {
    builtin_ordering_ = make_builtin_ordering(options.variable_order, model_);
    ordering_ = builtin_ordering_.get();
  }
  if (options.value_order == ValueOrder::custom && options.custom_value_ordering == nullptr) {
    throw std::invalid_argument("csp::Solver::solve: value_order is custom but "
                                "custom_value_ordering is null");
  }
  if (!(options.limits.seconds >= 0.0)) {
    throw std::invalid_argument("csp::Solver::solve: the time limit must be >= 0 seconds");
  }
  std::copy(initial_.words.begin(), initial_.words.end(), words_.begin());
  std::copy(initial_.sizes.begin(), initial_.sizes.end(), sizes_.begin());
  unfixed_count_ = static_cast<std::uint32_t>(
      std::count_if(sizes_.begin(), sizes_.end(), [](std::uint32_t size) { return size >= 2; }));
  trail_.clear();
  frames_.clear();
  value_stack_.clear();
  arc_queue_.reset(network_.arc_count());
  fix_queue_.reset(initial_.variable_count());
  propagator_queue_.reset(propagators_.size());
  std::fill(arc_queued_.begin(), arc_queued_.end(), 0);
  std::fill(propagator_queued_.begin(), propagator_queued_.end(), 0);
  failed_ = false;
  revision_source_ = no_variable;
  statistics_ = {};
}

SolveResult Engine::solve(const SolveOptions& options) {
  start_time_ = std::chrono::steady_clock::now();
  reset_state(options);
  SolveResult result;
  try {
    ordering_->start(view_);
    search(options, result);
  } catch (...) {
    undo_to(0);
    throw;
  }
  undo_to(0);  // partial constraints end in their initial state
  statistics_.seconds = elapsed_seconds();
  result.statistics = statistics_;
  return result;
}

double Engine::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

bool Engine::may_open_node(const SolveOptions& options, SearchStatus& status) const {
  if (statistics_.nodes >= options.limits.nodes) {
    status = SearchStatus::node_limit;
    return false;
  }
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
    status = SearchStatus::cancelled;
    return false;
  }
  // The clock is read every 64 nodes: cheap, and a node is short.
  if (statistics_.nodes % 64 != 0) return true;
  if (options.limits.seconds != std::numeric_limits<double>::infinity() &&
      elapsed_seconds() >= options.limits.seconds) {
    status = SearchStatus::time_limit;
    return false;
  }
  if (options.should_stop && options.should_stop()) {
    status = SearchStatus::stopped_by_callback;
    return false;
  }
  return true;
}

// Depth-first search as a loop. Invariant at the top: either the current node is consistent
// (propagation succeeded) and is expanded, or it failed / was a solution and the search goes
// back to the newest choice point with an untried alternative.
void Engine::search(const SolveOptions& options, SolveResult& result) {
  SearchStatus status = SearchStatus::exhausted;
  if (options.limits.solutions == 0) {
    result.status = SearchStatus::solution_limit;
    return;
  }
  if (!may_open_node(options, status)) {
    result.status = status;
    return;
  }
  ++statistics_.nodes;  // the root
  wake_arcs_on_any_change_ =
      options.propagation == Propagation::arc_consistency || options.root_arc_consistency;
  enqueue_root_events(wake_arcs_on_any_change_);
  bool consistent = propagate();
  wake_arcs_on_any_change_ = options.propagation == Propagation::arc_consistency;

  while (true) {
    if (!consistent) {
      ++statistics_.failures;
    } else if (unfixed_count_ == 0) {
      if (!global_constraints_hold()) {
        ++statistics_.failures;
      } else if (!record_solution(options, result, status)) {
        break;
      }
    } else {
      if (!may_open_node(options, status)) {
        break;
      }
      open_choice_point(options);
      consistent = try_next_alternative(frames_.back(), options.branching);
      continue;
    }
    // Back to the newest choice point that has an untried alternative.
    while (!frames_.empty() && frames_.back().next == frames_.back().end) {
      undo_to(frames_.back().trail_mark);
      value_stack_.resize(frames_.back().first_value);
      frames_.pop_back();
    }
    if (frames_.empty()) {
      status = SearchStatus::exhausted;
      break;
    }
    if (!may_open_node(options, status)) {
      break;
    }
    undo_to(frames_.back().trail_mark);
    ++statistics_.backtracks;
    consistent = try_next_alternative(frames_.back(), options.branching);
  }
  result.status = status;
}

// Pushes a choice point on the variable chosen by the ordering.
void Engine::open_choice_point(const SolveOptions& options) {
  const Variable x = ordering_->select(view_);
  if (x.index >= initial_.variable_count() || sizes_[x.index] < 2) {
    throw std::logic_error("csp: the variable ordering selected variable index " +
                           std::to_string(x.index) +
                           ", which is not an unfixed variable of the model");
  }
  Frame frame{trail_.size(), x.index, 0, 2, static_cast<std::uint32_t>(value_stack_.size()), 0};
  if (options.branching == Branching::binary) {
    frame.value = first_value(x.index, options);
  } else {
    append_ordered_values(x.index, options);
    frame.next = frame.first_value;
    frame.end = static_cast<std::uint32_t>(value_stack_.size());
  }
  frames_.push_back(frame);
  statistics_.max_depth = std::max<std::uint64_t>(statistics_.max_depth, frames_.size());
}

// Opens the child for the next alternative of `frame` (a new node) and propagates.
bool Engine::try_next_alternative(Frame& frame, Branching branching) {
  ++statistics_.nodes;
  const std::uint32_t alternative = frame.next++;
  bool consistent = false;
  if (branching == Branching::d_way) {
    consistent = assign_value(frame.var, value_stack_[alternative]);
  } else if (alternative == 0) {
    consistent = assign_value(frame.var, frame.value);
  } else {
    consistent = remove_value(frame.var, frame.value);
  }
  if (!consistent) {
    clear_queues();
    return false;
  }
  return propagate();
}

// ---- Values ----

Value Engine::first_value(std::uint32_t var, const SolveOptions& options) {
  switch (options.value_order) {
    case ValueOrder::ascending:
      return view_.min(Variable{var});
    case ValueOrder::descending:
      return view_.max(Variable{var});
    case ValueOrder::least_constraining:
    case ValueOrder::custom:
      break;
  }
  append_ordered_values(var, options);
  const Value first = value_stack_[value_stack_.size() - sizes_[var]];
  value_stack_.resize(value_stack_.size() - sizes_[var]);
  return first;
}

void Engine::append_ordered_values(std::uint32_t var, const SolveOptions& options) {
  const std::size_t first = value_stack_.size();
  view_.for_each_value(Variable{var}, [&](Value v) { value_stack_.push_back(v); });
  const std::span<Value> values(value_stack_.data() + first, value_stack_.size() - first);
  switch (options.value_order) {
    case ValueOrder::ascending:
      break;
    case ValueOrder::descending:
      std::reverse(values.begin(), values.end());
      break;
    case ValueOrder::least_constraining:
      order_least_constraining(var, values);
      break;
    case ValueOrder::custom: {
      options.custom_value_ordering->order(view_, Variable{var}, values);
      std::vector<Value> check(values.begin(), values.end());
      std::sort(check.begin(), check.end());
      std::vector<Value> domain = view_.values(Variable{var});
      if (check != domain) {
        throw std::logic_error("csp: the custom value ordering changed the set of values of '" +
                               model_.name(Variable{var}) + "' instead of permuting it");
      }
      break;
    }
  }
}

// Least-constraining value: cost(a) = number of values of unfixed neighbours that x = a rules
// out through binary constraints; ascending cost, then ascending value (stable sort).
void Engine::order_least_constraining(std::uint32_t var, std::span<Value> values) {
  cost_scratch_.assign(values.size(), 0);
  for (std::uint32_t index = network_.first_arc_from(var); index < network_.end_arc_from(var);
       ++index) {
    const Arc& arc = network_.arc(index);
    if (sizes_[arc.target] < 2) {
      continue;
    }
    const std::uint32_t target_begin = initial_.word_begin[arc.target];
    const std::uint32_t target_words = initial_.word_count(arc.target);
    for (std::size_t i = 0; i < values.size(); ++i) {
      ++statistics_.constraint_checks;
      if (arc.table != BinaryNetwork::no_table) {
        const std::uint64_t* row =
            network_.support_row(arc, initial_.bit_of(var, values[i]), target_words);
        for (std::uint32_t w = 0; w < target_words; ++w) {
          cost_scratch_[i] += count_bits(words_[target_begin + w] & ~row[w]);
        }
      } else {
        view_.for_each_value(Variable{arc.target}, [&](Value target_value) {
          cost_scratch_[i] += network_.allows(arc, values[i], target_value) ? 0 : 1;
        });
      }
    }
  }
  std::vector<std::pair<std::uint64_t, Value>> keyed;
  keyed.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    keyed.emplace_back(cost_scratch_[i], values[i]);
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = keyed[i].second;
  }
}

// ---- Leaves ----

bool Engine::global_constraints_hold() {
  for (const Model::GlobalConstraint& global : model_.global_constraints()) {
    ++statistics_.constraint_checks;
    if (!global.is_satisfied(view_)) {
      return false;
    }
  }
  return true;
}

// Returns false when the search must stop after this solution (and sets `status`).
bool Engine::record_solution(const SolveOptions& options, SolveResult& result,
                             SearchStatus& status) {
  ++statistics_.solutions;
  if (result.solutions.size() < options.stored_solutions) {
    Solution solution(initial_.variable_count());
    for (std::uint32_t var = 0; var < solution.size(); ++var) {
      solution[var] = view_.value(Variable{var});
    }
    result.solutions.push_back(std::move(solution));
  }
  if (options.on_solution && !options.on_solution(view_)) {
    status = SearchStatus::stopped_by_callback;
    return false;
  }
  if (statistics_.solutions >= options.limits.solutions) {
    status = SearchStatus::solution_limit;
    return false;
  }
  return true;
}

}  // namespace csp::detail
