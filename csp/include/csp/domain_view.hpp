#pragma once
// Read access to the current domains, and the interface a propagator works through (csp::Pruner).
//
// Representation: the domain of a variable whose values lie in [base, base + span) is a bitset
// of ceil(span / 64) machine words, bit i standing for the value base + i. A domain of at most 64
// consecutive values is therefore a single word (the fast path of the engine: forward checking
// on it is one AND). Larger domains use several words and work the same way.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "csp/variable.hpp"

namespace csp {

namespace detail {
class Kernel;
}

/// Read-only view of the domains of all variables of a model during a solve.
/// A variable is "fixed" when its domain holds exactly one value.
/// The view stays valid for the lifetime of the csp::Solver that handed it out.
class DomainView {
 public:
  std::size_t variable_count() const noexcept { return sizes_.size(); }

  /// Number of values currently in the domain of `x`.
  std::uint32_t size(Variable x) const { return sizes_[x.index]; }
  bool is_fixed(Variable x) const { return sizes_[x.index] == 1; }

  /// The value of a fixed variable (precondition: is_fixed(x)); for an unfixed one, its minimum.
  /// These three are inline: propagators call them once or more per fixed variable.
  Value value(Variable x) const { return min(x); }
  Value min(Variable x) const {
    const std::uint32_t first = word_begin_[x.index];
    for (std::uint32_t slot = first; slot < word_begin_[x.index + 1]; ++slot) {
      if (words_[slot] != 0) {
        return base_[x.index] + static_cast<Value>((slot - first) * 64) +
               std::countr_zero(words_[slot]);
      }
    }
    return base_[x.index];  // empty domain (only seen inside a failing propagation)
  }
  Value max(Variable x) const;
  bool contains(Variable x, Value v) const {
    const std::int64_t bit = std::int64_t{v} - base_[x.index];
    const std::uint32_t first = word_begin_[x.index];
    if (bit < 0 || bit >= std::int64_t{word_begin_[x.index + 1] - first} * 64) return false;
    return (words_[first + static_cast<std::uint32_t>(bit / 64)] >> (bit % 64)) & 1U;
  }

  /// Calls `visit(value)` for every value of the domain of `x`, in ascending order.
  template <class Visitor>
  void for_each_value(Variable x, Visitor&& visit) const {
    const std::uint32_t first = word_begin_[x.index];
    const std::uint32_t last = word_begin_[x.index + 1];
    for (std::uint32_t slot = first; slot < last; ++slot) {
      for (std::uint64_t word = words_[slot]; word != 0; word &= word - 1) {
        visit(static_cast<Value>(base_[x.index] + static_cast<Value>((slot - first) * 64) +
                                 std::countr_zero(word)));
      }
    }
  }

  /// The domain of `x` in ascending order.
  std::vector<Value> values(Variable x) const;

 private:
  friend class detail::Kernel;
  DomainView(std::span<const std::uint64_t> words, std::span<const std::uint32_t> word_begin,
             std::span<const std::uint32_t> sizes, std::span<const Value> base)
      : words_(words), word_begin_(word_begin), sizes_(sizes), base_(base) {}

  std::span<const std::uint64_t> words_;       // all domain bitsets, one after the other
  std::span<const std::uint32_t> word_begin_;  // variable i owns words [begin[i], begin[i+1])
  std::span<const std::uint32_t> sizes_;       // cached popcount of each domain
  std::span<const Value> base_;                // value of bit 0 of each domain
};

/// Handed to csp::Propagator::propagate: read the domains, remove values, take the newly fixed
/// variables and save undo tokens. Every removal goes through the kernel's trail, so it is undone
/// when the search backtracks, and wakes the propagators watching the variable (the running one
/// only if it reports PropagationStatus::not_fixpoint). Each removal returns false when the
/// domain became empty (the propagator should then return PropagationStatus::failed at once).
class Pruner {
 public:
  const DomainView& domains() const noexcept { return domains_; }

  /// Removes `v` from the domain of `x` (no-op if absent).
  bool remove(Variable x, Value v);
  /// Reduces the domain of `x` to {v}; false if `v` was not in it.
  bool assign(Variable x, Value v);
  /// Removes every value below `lowest_kept` (resp. above `highest_kept`).
  bool remove_below(Variable x, Value lowest_kept);
  bool remove_above(Variable x, Value highest_kept);

  /// The next variable of the scope fixed since the previous run, in fixing order (this run's
  /// own fixings included, as they happen); nullopt when there is none left. Inline: a partial
  /// constraint takes one per fixed variable.
  std::optional<Variable> next_fixed() {
    while (taken_ < fixed_.size()) {
      const Variable x{fixed_[taken_++]};
      if (domains_.is_fixed(x)) {  // not wiped out since
        ++handed_out_;
        return x;
      }
    }
    return std::nullopt;
  }
  /// Records `token` on the trail: Propagator::undo(domains, token) is called when the search
  /// backtracks above this point.
  void save_for_undo(std::uint64_t token);

 private:
  friend class detail::Kernel;
  Pruner(detail::Kernel& kernel, const DomainView& domains, std::uint32_t propagator,
         const std::vector<std::uint32_t>& fixed)
      : kernel_(kernel), domains_(domains), propagator_(propagator), fixed_(fixed) {}

  detail::Kernel& kernel_;
  const DomainView& domains_;
  std::uint32_t propagator_;                 // index of the running propagator in the kernel
  const std::vector<std::uint32_t>& fixed_;  // its newly fixed variables (grows during the run)
  std::size_t taken_ = 0;                    // how many of them next_fixed() has looked at
  std::uint64_t handed_out_ = 0;             // how many it has returned (constraint checks)
};

}  // namespace csp
