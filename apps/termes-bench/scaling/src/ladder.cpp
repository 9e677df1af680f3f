#include "scaling/ladder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace termes::scaling {

std::vector<std::uint32_t> default_ladder(std::uint64_t max_locations) {
  std::vector<std::uint32_t> sides;
  // Cells 10^(k/2), so sides 10^(k/4); k = 2 gives 3 x 3 = 9 cells, about 10 locations.
  for (int k = 2;; ++k) {
    const auto side = static_cast<std::uint32_t>(std::lround(std::pow(10.0, k / 4.0)));
    if (std::uint64_t{side} * side > max_locations) break;
    sides.push_back(side);
  }
  return sides;
}

std::vector<std::uint32_t> sizes_for_family(const std::vector<std::uint32_t>& ladder,
                                            Family family) {
  std::vector<std::uint32_t> sizes;
  std::copy_if(ladder.begin(), ladder.end(), std::back_inserter(sizes),
               [&](std::uint32_t side) { return side >= minimum_size(family); });
  return sizes;
}

namespace {

std::uint32_t parse_side(std::string_view text, std::string_view whole) {
  std::uint32_t side = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), side);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size() || side == 0)
    throw std::invalid_argument(fmt::format(
        "--sizes {}: '{}' is not a grid side (expected a positive integer)", whole, text));
  return side;
}

}  // namespace

std::vector<std::uint32_t> parse_sizes(std::string_view text) {
  if (const auto colon = text.find(':'); colon != std::string_view::npos) {
    const std::uint32_t from = parse_side(text.substr(0, colon), text);
    const std::uint32_t to = parse_side(text.substr(colon + 1), text);
    if (from > to)
      throw std::invalid_argument(fmt::format("--sizes {}: FROM:TO needs FROM <= TO", text));
    std::vector<std::uint32_t> sizes;
    for (const std::uint32_t side : default_ladder(std::uint64_t{to} * to))
      if (side >= from) sizes.push_back(side);
    if (sizes.empty())
      throw std::invalid_argument(fmt::format(
          "--sizes {}: no side of the default ladder (3, 6, 10, 18, 32, ...) lies in that range",
          text));
    return sizes;
  }
  std::vector<std::uint32_t> sizes;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    sizes.push_back(parse_side(text.substr(begin, comma - begin), text));
    begin = comma + 1;
  }
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  return sizes;
}

std::string size_problem(Family family, std::uint32_t size) {
  if (size < minimum_size(family))
    return fmt::format("the family {} needs a size of at least {} (got {})", to_string(family),
                       minimum_size(family), size);
  if (size > maximum_size)
    return fmt::format("size {} is too large: at most {} (a grid of 2^32 cells)", size,
                       maximum_size);
  return {};
}

}  // namespace termes::scaling
