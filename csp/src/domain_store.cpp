#include "domain_store.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace csp::detail {

DomainStore DomainStore::from_model(const Model& model) {
  DomainStore store;
  const auto count = static_cast<std::uint32_t>(model.variable_count());
  store.word_begin.reserve(count + std::size_t{1});
  store.sizes.reserve(count);
  store.base.reserve(count);
  store.spans.reserve(count);
  std::uint64_t total_words = 0;
  for (std::uint32_t var = 0; var < count; ++var) {
    const Model::VariableDeclaration& declared = model.declaration(Variable{var});
    const auto span = static_cast<std::uint32_t>(std::int64_t{declared.max} - declared.min + 1);
    store.word_begin.push_back(static_cast<std::uint32_t>(total_words));
    store.base.push_back(declared.min);
    store.spans.push_back(span);
    total_words += (span + 63) / 64;
    if (total_words >= (std::uint64_t{1} << 31)) {
      throw std::invalid_argument(
          "csp::Solver: the domains of the model need 2^31 or more "
          "bitset words (at variable '" +
          declared.name + "')");
    }
  }
  store.word_begin.push_back(static_cast<std::uint32_t>(total_words));
  store.words.assign(total_words, 0);
  for (std::uint32_t var = 0; var < count; ++var) {
    const Model::VariableDeclaration& declared = model.declaration(Variable{var});
    std::uint64_t* domain = store.words.data() + store.word_begin[var];
    if (declared.sparse_values.empty()) {
      const std::uint32_t span = store.spans[var];
      for (std::uint32_t word = 0; word < span / 64; ++word) domain[word] = ~std::uint64_t{0};
      if (span % 64 != 0) domain[span / 64] = (std::uint64_t{1} << (span % 64)) - 1;
      store.sizes.push_back(span);
    } else {
      for (const Value v : declared.sparse_values) {
        const auto bit = static_cast<std::uint32_t>(std::int64_t{v} - declared.min);
        domain[bit / 64] |= std::uint64_t{1} << (bit % 64);
      }
      store.sizes.push_back(static_cast<std::uint32_t>(declared.sparse_values.size()));
    }
  }
  return store;
}

}  // namespace csp::detail
