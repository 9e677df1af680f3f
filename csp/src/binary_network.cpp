#include "binary_network.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace csp::detail {

namespace {

std::uint32_t lower_of(const BinaryConstraint& c) { return std::min(c.x.index, c.y.index); }
std::uint32_t upper_of(const BinaryConstraint& c) { return std::max(c.x.index, c.y.index); }

// FNV-1a over the words of a table (Fowler, Noll, Vo).
std::uint64_t hash_words(const std::vector<std::uint64_t>& words) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const std::uint64_t word : words) hash = (hash ^ word) * 1099511628211ULL;
  return hash ^ words.size();
}

template <class Visitor>
void for_each_bit(const DomainStore& domains, std::uint32_t var, Visitor&& visit) {
  const std::uint32_t first = domains.word_begin[var];
  for (std::uint32_t slot = first; slot < domains.word_begin[var + 1]; ++slot)
    for (std::uint64_t word = domains.words[slot]; word != 0; word &= word - 1)
      visit((slot - first) * 64 + static_cast<std::uint32_t>(std::countr_zero(word)));
}

}  // namespace

void apply_unary_constraints(const Model& model, DomainStore& domains) {
  for (const BinaryConstraint& constraint : model.binary_constraints()) {
    if (constraint.x != constraint.y) continue;
    const std::uint32_t var = constraint.x.index;
    for_each_bit(domains, var, [&](std::uint32_t bit) {
      const Value v = domains.base[var] + static_cast<Value>(bit);
      if (!constraint.allows(v, v)) domains.remove_bit(var, bit);
    });
  }
}

namespace {

// Sorts `items` stably by key(item) < key_count, in linear time (counting sort).
template <class Key>
void counting_sort(std::vector<std::uint32_t>& items, std::uint32_t key_count, Key key,
                   const BuildCheck& check) {
  std::vector<std::uint32_t> start(key_count + std::size_t{1}, 0);
  for (const std::uint32_t item : items) ++start[key(item) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  check();
  std::vector<std::uint32_t> sorted(items.size());
  for (const std::uint32_t item : items) sorted[start[key(item)]++] = item;
  items = std::move(sorted);
  check();
}

}  // namespace

BinaryNetwork::BinaryNetwork(const Model& model, const DomainStore& domains,
                             const BuildCheck& check)
    : model_(model) {
  const std::vector<BinaryConstraint>& constraints = model.binary_constraints();
  for (std::uint32_t index = 0; index < constraints.size(); ++index)
    if (constraints[index].x != constraints[index].y) constraint_order_.push_back(index);
  check();
  // By (lower, upper) variable, stably: two counting sorts (least significant key first) rather
  // than a comparison sort, so that 10^6 variables take linear time.
  const std::uint32_t variable_count = domains.variable_count();
  counting_sort(
      constraint_order_, variable_count, [&](std::uint32_t c) { return upper_of(constraints[c]); },
      check);
  counting_sort(
      constraint_order_, variable_count, [&](std::uint32_t c) { return lower_of(constraints[c]); },
      check);

  // One merged constraint per pair; two arcs each, laid out by source (counting sort).
  arc_begin_.assign(variable_count + std::size_t{1}, 0);
  std::vector<std::uint32_t> uppers;
  for (std::uint32_t first = 0; first < constraint_order_.size();) {
    const BinaryConstraint& head = constraints[constraint_order_[first]];
    std::uint32_t last = first + 1;
    while (last < constraint_order_.size() &&
           lower_of(constraints[constraint_order_[last]]) == lower_of(head) &&
           upper_of(constraints[constraint_order_[last]]) == upper_of(head))
      ++last;
    pairs_.push_back({lower_of(head), first, last});
    uppers.push_back(upper_of(head));
    ++arc_begin_[lower_of(head) + 1];
    ++arc_begin_[upper_of(head) + 1];
    first = last;
  }
  std::partial_sum(arc_begin_.begin(), arc_begin_.end(), arc_begin_.begin());

  arcs_.resize(pairs_.size() * 2);
  std::vector<std::uint32_t> next_slot(arc_begin_.begin(), arc_begin_.end() - 1);
  for (std::uint32_t index = 0; index < pairs_.size(); ++index) {
    if ((index & 0xffffu) == 0) check();
    const std::uint32_t lower = pairs_[index].lower;
    const std::uint32_t upper = uppers[index];
    std::uint32_t lower_to_upper = no_table;
    std::uint32_t upper_to_lower = no_table;
    build_tables(domains, pairs_[index], upper, lower_to_upper, upper_to_lower);
    const std::uint32_t from_lower = next_slot[lower]++;
    const std::uint32_t from_upper = next_slot[upper]++;
    arcs_[from_lower] = {lower, upper, from_upper, lower_to_upper, index};
    arcs_[from_upper] = {upper, lower, from_lower, upper_to_lower, index};
  }
}

void BinaryNetwork::build_tables(const DomainStore& domains, const PairConstraint& pair,
                                 std::uint32_t upper, std::uint32_t& lower_to_upper,
                                 std::uint32_t& upper_to_lower) {
  const std::uint32_t lower = pair.lower;
  const std::uint64_t cells = std::uint64_t{domains.spans[lower]} * domains.spans[upper];
  const std::uint32_t lower_words = domains.word_count(lower);
  const std::uint32_t upper_words = domains.word_count(upper);
  const std::uint64_t needed = std::uint64_t{domains.spans[lower]} * upper_words +
                               std::uint64_t{domains.spans[upper]} * lower_words;
  if (cells > max_table_cells || table_words_.size() + needed > max_table_words)
    return;  // predicates are evaluated instead
  std::vector<std::uint64_t> forward(std::size_t{domains.spans[lower]} * upper_words, 0);
  std::vector<std::uint64_t> backward(std::size_t{domains.spans[upper]} * lower_words, 0);
  for_each_bit(domains, lower, [&](std::uint32_t a) {
    const Value lower_value = domains.base[lower] + static_cast<Value>(a);
    for_each_bit(domains, upper, [&](std::uint32_t b) {
      const Value upper_value = domains.base[upper] + static_cast<Value>(b);
      if (pair_allows(pair, lower_value, upper_value)) {
        forward[std::size_t{a} * upper_words + b / 64] |= std::uint64_t{1} << (b % 64);
        backward[std::size_t{b} * lower_words + a / 64] |= std::uint64_t{1} << (a % 64);
      }
    });
  });
  lower_to_upper = intern_table(forward);
  upper_to_lower = intern_table(backward);
}

std::uint32_t BinaryNetwork::intern_table(const std::vector<std::uint64_t>& table) {
  const std::uint64_t hash = hash_words(table);
  const auto [first, last] = interned_.equal_range(hash);
  for (auto it = first; it != last; ++it) {
    const auto [offset, length] = it->second;
    if (length == table.size() &&
        std::equal(table.begin(), table.end(), table_words_.begin() + offset))
      return offset;
  }
  const auto offset = static_cast<std::uint32_t>(table_words_.size());
  table_words_.insert(table_words_.end(), table.begin(), table.end());
  interned_.emplace(hash, std::pair{offset, static_cast<std::uint32_t>(table.size())});
  return offset;
}

bool BinaryNetwork::pair_allows(const PairConstraint& pair, Value lower_value,
                                Value upper_value) const {
  const std::vector<BinaryConstraint>& constraints = model_.binary_constraints();
  for (std::uint32_t k = pair.first; k < pair.last; ++k) {
    const BinaryConstraint& constraint = constraints[constraint_order_[k]];
    const bool allowed = constraint.x.index == pair.lower
                             ? constraint.allows(lower_value, upper_value)
                             : constraint.allows(upper_value, lower_value);
    if (!allowed) return false;
  }
  return true;
}

bool BinaryNetwork::allows(const Arc& arc, Value source_value, Value target_value) const {
  const PairConstraint& pair = pairs_[arc.pair];
  return arc.source == pair.lower ? pair_allows(pair, source_value, target_value)
                                  : pair_allows(pair, target_value, source_value);
}

}  // namespace csp::detail
