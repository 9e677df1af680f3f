#include "csp/domain_view.hpp"

#include <bit>

namespace csp {

Value DomainView::min(Variable x) const {
  const std::uint32_t first = word_begin_[x.index];
  for (std::uint32_t slot = first; slot < word_begin_[x.index + 1]; ++slot) {
    if (words_[slot] != 0) {
      return base_[x.index] + static_cast<Value>((slot - first) * 64) +
             std::countr_zero(words_[slot]);
    }
  }
  return base_[x.index];  // empty domain (only seen inside a failing propagation)
}

Value DomainView::max(Variable x) const {
  const std::uint32_t first = word_begin_[x.index];
  for (std::uint32_t slot = word_begin_[x.index + 1]; slot-- > first;) {
    if (words_[slot] != 0) {
      return base_[x.index] + static_cast<Value>((slot - first) * 64) + 63 -
             std::countl_zero(words_[slot]);
    }
  }
  return base_[x.index];
}

bool DomainView::contains(Variable x, Value v) const {
  const std::int64_t bit = std::int64_t{v} - base_[x.index];
  const std::uint32_t first = word_begin_[x.index];
  if (bit < 0 || bit >= std::int64_t{word_begin_[x.index + 1] - first} * 64) {
    return false;
  }
  return (words_[first + static_cast<std::uint32_t>(bit / 64)] >> (bit % 64)) & 1U;
}

std::vector<Value> DomainView::values(Variable x) const {
  std::vector<Value> result;
  result.reserve(size(x));
  for_each_value(x, [&](Value v) { result.push_back(v); });
  return result;
}

}  // namespace csp
