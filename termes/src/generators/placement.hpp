// Where the generators put the start and the exits (GeneratorOptions::start and ::exits).
// Internal to the generators library.
#pragma once

#include <cstdint>
#include <vector>

#include "termes/generators/generators.hpp"
#include "termes/model/map.hpp"
#include "termes/model/random.hpp"
#include "termes/model/structure.hpp"

namespace termes::generators {

// The border cells of an n x n grid clockwise from the top-left corner: position p of 4(n-1).
Cell border_cell(std::uint32_t n, std::uint32_t p);
// The corners of an n x n grid clockwise from the top-left (fewer if n == 1).
std::vector<Index> corners(const Structure& s);

// On a full square (every cell a location, no roles yet): the start as `options.start` asks and
// `options.exits` corners as exits. With the start in a corner it is one chosen by `random` and
// the first exit the opposite corner; the other exits are random corners. Throws
// std::invalid_argument if the square has fewer free corners than exits.
void place_square_roles(Structure& s, const GeneratorOptions& options, Random& random);

// On a structure whose locations are placed: the start and the exits on the border as
// GeneratorOptions::start and ::exits ask (docs/formats.md, "Several exits"). The start: the
// top-left corner, a random border location or a random location. The exits: with the start in
// the corner, the opposite corner and then cells spread along the border on both sides of it;
// otherwise random border cells at least two steps from the start and each other. An exit that
// would lie between two locations gets a hole in the next border cell clockwise. `protect`
// (per cell) receives the start, the exits, their neighbours and those holes.
void place_border_roles(Structure& s, const GeneratorOptions& options, Random& random,
                        std::vector<std::uint8_t>& protect);

}  // namespace termes::generators
