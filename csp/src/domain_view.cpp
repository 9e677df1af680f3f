#include "csp/domain_view.hpp"

#include <bit>

namespace csp {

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

std::vector<Value> DomainView::values(Variable x) const {
  std::vector<Value> result;
  result.reserve(size(x));
  for_each_value(x, [&](Value v) { result.push_back(v); });
  return result;
}

}  // namespace csp
