#pragma once
// Internal: the binary constraints of a model compiled into arcs for forward checking / AC-3.
//
// All binary constraints on the same pair of variables are merged into one constraint (their
// conjunction), seen from both sides as two arcs. An arc (target <- source) is revised by
// removing the values of `target` without support in the domain of `source`.
// When span(source) * span(target) <= max_table_cells, each arc gets a support table: for each
// value a of the source a bitset row of the target values compatible with it, so that forward
// checking after `source = a` is dom(target) &= row(a), one AND per word. Identical tables are
// stored once (N-Queens has one table per row distance, edge-direction models a handful).
// Larger pairs fall back to evaluating the predicates.

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "csp/model.hpp"
#include "csp/solver.hpp"
#include "domain_store.hpp"

namespace csp::detail {

struct Arc {
  std::uint32_t source;
  std::uint32_t target;
  std::uint32_t reverse;  // the arc (source <- target)
  std::uint32_t table;    // offset of the support table in the table storage, or no_table
  std::uint32_t pair;     // index of the merged pair constraint
};

/// Asked now and then while the solver's data structures are built (about a second for 10^6
/// variables), so that the first solve's time limit and cancellation cover the building too. It
/// throws BuildInterrupted to stop the building.
using BuildCheck = std::function<void()>;
struct BuildInterrupted {
  SearchStatus status;  // time_limit or cancelled
};

class BinaryNetwork {
 public:
  static constexpr std::uint32_t no_table = UINT32_MAX;
  static constexpr std::uint64_t max_table_cells = std::uint64_t{1} << 16;
  static constexpr std::uint64_t max_table_words = std::uint64_t{1} << 24;

  /// `domains`: the initial domains (after unary constraints); used to size and fill tables.
  BinaryNetwork(const Model& model, const DomainStore& domains, const BuildCheck& check);

  std::uint32_t arc_count() const { return static_cast<std::uint32_t>(arcs_.size()); }
  const Arc& arc(std::uint32_t index) const { return arcs_[index]; }
  /// Indices [first, last) of the arcs whose source is `var`.
  std::uint32_t first_arc_from(std::uint32_t var) const { return arc_begin_[var]; }
  std::uint32_t end_arc_from(std::uint32_t var) const { return arc_begin_[var + 1]; }

  /// Row of the support table of `arc` for the source value with bit index `source_bit`.
  const std::uint64_t* support_row(const Arc& arc, std::uint32_t source_bit,
                                   std::uint32_t target_words) const {
    return table_words_.data() + arc.table + std::size_t{source_bit} * target_words;
  }
  /// Whether (source = source_value, target = target_value) satisfies every constraint on the
  /// pair of the arc (evaluates the declared constraints).
  bool allows(const Arc& arc, Value source_value, Value target_value) const;
  /// Number of 64-bit words used by all (deduplicated) support tables.
  std::size_t table_words() const { return table_words_.size(); }

 private:
  struct PairConstraint {
    std::uint32_t lower;        // the variable of smaller index
    std::uint32_t first, last;  // its constraints: constraint_order_[first, last)
  };

  bool pair_allows(const PairConstraint& pair, Value lower_value, Value upper_value) const;
  std::uint32_t intern_table(const std::vector<std::uint64_t>& table);
  void build_tables(const DomainStore& domains, const PairConstraint& pair, std::uint32_t upper,
                    std::uint32_t& lower_to_upper, std::uint32_t& upper_to_lower);

  const Model& model_;
  std::vector<std::uint32_t> constraint_order_;  // binary constraints sorted by pair
  std::vector<PairConstraint> pairs_;
  std::vector<Arc> arcs_;                 // sorted by source
  std::vector<std::uint32_t> arc_begin_;  // size: variable count + 1
  std::vector<std::uint64_t> table_words_;
  // Content hash -> (offset, length) of the stored tables with that hash.
  std::unordered_multimap<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> interned_;
};

/// Removes from `domains` the values violating binary constraints declared on (x, x).
void apply_unary_constraints(const Model& model, DomainStore& domains);

}  // namespace csp::detail
