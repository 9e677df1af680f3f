// Size ladders of the scaling experiments. A size n is an n x n grid (n*n cells; every family
// but rafts has a location in every cell, rafts too).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "termes/generators/generators.hpp"

namespace termes::scaling {

// Grid sides whose cell counts step by half a decade, 10^(k/2) for k = 2, 3, ... while at most
// max_locations: 3, 6, 10, 18, 32, 56, 100, 178, 316, 562, 1000 (9 to 10^6 cells) for the
// default 10^6. Each side is round(10^(k/4)).
std::vector<std::uint32_t> default_ladder(std::uint64_t max_locations = 1'000'000);

// The sides of `ladder` that `family` accepts (minimum_size(family) and up).
std::vector<std::uint32_t> sizes_for_family(const std::vector<std::uint32_t>& ladder,
                                            Family family);

// "--sizes" text: a comma-separated list of sides ("3,10,32"), or FROM:TO for the sides of the
// default ladder between FROM and TO inclusive ("10:316"). Sorted ascending without repeats
// (a series runs from small to large). Throws std::invalid_argument naming the offending part.
std::vector<std::uint32_t> parse_sizes(std::string_view text);

// Largest side generate() accepts (2^32 cells).
inline constexpr std::uint32_t maximum_size = 65536;

// Why `family` cannot be generated at `size` (below minimum_size or above maximum_size), or an
// empty string.
std::string size_problem(Family family, std::uint32_t size);

}  // namespace termes::scaling
