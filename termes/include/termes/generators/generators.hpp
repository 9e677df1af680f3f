// Structure families of the paper's Fig. 4, deterministic for a given seed. Each generated
// structure comes with its proof: a valid map (checked by the validator in the tests) for the
// buildable families, a certificate of unbuildability for the others. docs/formats.md describes
// the constructions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

enum class Family {
  flat,                // A: n x n, height 1, start top-left, exit bottom-right
  random_buildable,    // B: n x n, heights 1..H, built together with a valid map
  random_unbuildable,  // C: n x n, heights 1..H, with a pocket behind a cut vertex
  rafts,               // D: raised rafts joined by one-cell-wide bridges, entered by one ramp
  terrain,             // towers and steps with holes and cliffs: buildable or not, unknown
};
inline constexpr Family all_families[] = {Family::flat, Family::random_buildable,
                                          Family::random_unbuildable, Family::rafts,
                                          Family::terrain};
// The four families of the paper's Fig. 4 (A-D), the experiment termes-bench replicates.
inline constexpr Family fig4_families[] = {Family::flat, Family::random_buildable,
                                           Family::random_unbuildable, Family::rafts};
const char* to_string(Family f);
std::optional<Family> family_from_string(std::string_view name);

struct GeneratorOptions {
  std::uint32_t size = 10;  // n: the grid is n x n
  std::uint64_t seed = 1;   // the random families are a function of (size, seed, max_height)
  Height max_height = 7;    // the random families use heights 1..max_height
  // terrain only: the fraction of locations turned into holes or moved to make cliffs
  // (0 <= holes <= 0.5), and how many exits on the outer boundary (the first in the corner
  // opposite the start).
  double holes = 0.05;
  std::uint32_t exits = 1;
};

struct GeneratedStructure {
  Structure structure;
  std::optional<Map> witness;      // a valid map, for the buildable families
  std::string unbuildable_reason;  // the certificate's reason, for the unbuildable families
  // (terrain has neither: whether it is buildable is for a complete compiler to find out)
};

// Smallest size accepted by each family.
std::uint32_t minimum_size(Family f);

// Throws std::invalid_argument for a size below minimum_size or a max_height too small for the
// family (random families need at least 3 for their construction; rafts ignore it), and for
// terrain options out of range (holes, exits).
GeneratedStructure generate(Family family, const GeneratorOptions& options);

// The terrain family (docs/formats.md, "terrain"): smooth towers and steps raised by legal brick
// increments, then holes and cliffs at density options.holes, repaired until the traversable
// graph is connected, every location has at least two traversable neighbours and no cut vertex
// betrays unbuildability (check_biconnected finds nothing). Start (0,0),
// the first exit (n-1,n-1), further exits on the outer boundary. generate() calls it.
GeneratedStructure generate_terrain(const GeneratorOptions& options);

}  // namespace termes
