// The branchers (brancher.hpp) and the value orders they take their values from.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "brancher.hpp"

namespace csp::detail {

namespace {

// Least-constraining value (csp::ValueOrder::least_constraining): cost(a) = number of values of
// unfixed neighbours that x = a rules out through binary constraints; ascending cost, then
// ascending value.
class LeastConstrainingValues final : public ValueOrdering {
 public:
  explicit LeastConstrainingValues(Kernel& kernel) : kernel_(kernel) {}

  void order(const DomainView& domains, Variable x, std::span<Value> values) override {
    const BinaryNetwork& network = kernel_.network();
    const DomainStore& initial = kernel_.initial();
    cost_.assign(values.size(), 0);
    for (std::uint32_t index = network.first_arc_from(x.index);
         index < network.end_arc_from(x.index); ++index) {
      const Arc& arc = network.arc(index);
      if (kernel_.size(arc.target) < 2) continue;
      const std::uint32_t target_begin = initial.word_begin[arc.target];
      const std::uint32_t target_words = initial.word_count(arc.target);
      for (std::size_t i = 0; i < values.size(); ++i) {
        ++kernel_.statistics().constraint_checks;
        if (arc.table != BinaryNetwork::no_table) {
          const std::uint64_t* row =
              network.support_row(arc, initial.bit_of(x.index, values[i]), target_words);
          for (std::uint32_t w = 0; w < target_words; ++w)
            cost_[i] += count_bits(kernel_.word(target_begin + w) & ~row[w]);
        } else {
          domains.for_each_value(
              Variable{arc.target},
              [&](Value target_value) {
                cost_[i] += network.allows(arc, values[i], target_value) ? 0 : 1;
              });
        }
      }
    }
    keyed_.clear();
    for (std::size_t i = 0; i < values.size(); ++i) keyed_.emplace_back(cost_[i], values[i]);
    std::sort(keyed_.begin(), keyed_.end());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = keyed_[i].second;
  }

 private:
  Kernel& kernel_;
  std::vector<std::uint64_t> cost_;
  std::vector<std::pair<std::uint64_t, Value>> keyed_;
};

// The variable `ordering` selects, checked to be an unfixed variable of the model.
std::uint32_t selected_variable(const Kernel& kernel, VariableOrdering& ordering) {
  const Variable x = ordering.select(kernel.domains());
  if (x.index >= kernel.variable_count() || kernel.size(x.index) < 2) {
    throw std::logic_error("csp: the variable ordering selected variable index " +
                           std::to_string(x.index) +
                           ", which is not an unfixed variable of the model");
  }
  return x.index;
}

// Two children: x = v, then x != v (Gecode's binary branching, csp::Branching::binary). After
// the refutation the node is a new node, so the ordering chooses again.
class BinaryBrancher final : public Brancher {
 public:
  BinaryBrancher(Kernel& kernel, VariableOrdering& ordering, const SolveOptions& options)
      : kernel_(kernel), ordering_(ordering), values_(kernel, options) {}

  Choice choice() override {
    const std::uint32_t var = selected_variable(kernel_, ordering_);
    return Choice{var, 2, 0, values_.first(var)};
  }
  bool commit(const Choice& choice, std::uint32_t alternative) override {
    return alternative == 0 ? kernel_.assign_value(choice.var, choice.value)
                            : kernel_.remove_value(choice.var, choice.value);
  }

 private:
  Kernel& kernel_;
  VariableOrdering& ordering_;
  ValueSelection values_;
};

// One child per value, x = v1, x = v2, ... in the value order (csp::Branching::d_way). The
// values of the open choices live on one stack, newest last.
class DWayBrancher final : public Brancher {
 public:
  DWayBrancher(Kernel& kernel, VariableOrdering& ordering, const SolveOptions& options)
      : kernel_(kernel), ordering_(ordering), values_(kernel, options) {}

  Choice choice() override {
    const std::uint32_t var = selected_variable(kernel_, ordering_);
    const auto first = static_cast<std::uint32_t>(value_stack_.size());
    values_.append_ordered(var, value_stack_);
    return Choice{var, static_cast<std::uint32_t>(value_stack_.size()) - first, first, 0};
  }
  bool commit(const Choice& choice, std::uint32_t alternative) override {
    return kernel_.assign_value(choice.var, value_stack_[choice.first_value + alternative]);
  }
  void release(const Choice& choice) override { value_stack_.resize(choice.first_value); }

 private:
  Kernel& kernel_;
  VariableOrdering& ordering_;
  ValueSelection values_;
  std::vector<Value> value_stack_;
};

}  // namespace

ValueSelection::ValueSelection(Kernel& kernel, const SolveOptions& options)
    : kernel_(kernel), order_(options.value_order) {
  if (order_ == ValueOrder::custom) {
    if (options.custom_value_ordering == nullptr) {
      throw std::invalid_argument(
          "csp::Solver::solve: value_order is custom but "
          "custom_value_ordering is null");
    }
    ordering_ = options.custom_value_ordering;
  } else if (order_ == ValueOrder::least_constraining) {
    least_constraining_ = std::make_unique<LeastConstrainingValues>(kernel);
    ordering_ = least_constraining_.get();
  }
}

ValueSelection::~ValueSelection() = default;

Value ValueSelection::first(std::uint32_t var) {
  switch (order_) {
    case ValueOrder::ascending:
      return kernel_.domains().min(Variable{var});
    case ValueOrder::descending:
      return kernel_.domains().max(Variable{var});
    case ValueOrder::least_constraining:
    case ValueOrder::custom:
      break;
  }
  scratch_.clear();
  append_ordered(var, scratch_);
  return scratch_.front();
}

void ValueSelection::append_ordered(std::uint32_t var, std::vector<Value>& values) {
  const DomainView& domains = kernel_.domains();
  const std::size_t first = values.size();
  domains.for_each_value(Variable{var}, [&](Value v) { values.push_back(v); });
  const std::span<Value> appended(values.data() + first, values.size() - first);
  switch (order_) {
    case ValueOrder::ascending:
      break;
    case ValueOrder::descending:
      std::reverse(appended.begin(), appended.end());
      break;
    case ValueOrder::least_constraining:
      ordering_->order(domains, Variable{var}, appended);
      break;
    case ValueOrder::custom: {
      ordering_->order(domains, Variable{var}, appended);
      // A permutation of the domain: sorted, it is the domain again (no allocation per node).
      sorted_.assign(appended.begin(), appended.end());
      std::sort(sorted_.begin(), sorted_.end());
      bool permuted = sorted_.size() == domains.size(Variable{var});
      std::size_t next = 0;
      domains.for_each_value(Variable{var}, [&](Value v) {
        permuted = permuted && next < sorted_.size() && sorted_[next++] == v;
      });
      if (!permuted) {
        throw std::logic_error("csp: the custom value ordering changed the set of values of '" +
                               kernel_.model().name(Variable{var}) + "' instead of permuting it");
      }
      break;
    }
  }
}

std::unique_ptr<Brancher> make_brancher(Kernel& kernel, VariableOrdering& ordering,
                                        const SolveOptions& options) {
  if (options.branching == Branching::d_way)
    return std::make_unique<DWayBrancher>(kernel, ordering, options);
  return std::make_unique<BinaryBrancher>(kernel, ordering, options);
}

}  // namespace csp::detail
