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
  castle,              // a stepped keep with towers in a moat, bridges, rubble: unknown
};
inline constexpr Family all_families[] = {
    Family::flat,  Family::random_buildable, Family::random_unbuildable,
    Family::rafts, Family::terrain,          Family::castle};
// The four families of the paper's Fig. 4 (A-D), the experiment termes-bench replicates.
inline constexpr Family fig4_families[] = {Family::flat, Family::random_buildable,
                                           Family::random_unbuildable, Family::rafts};
const char* to_string(Family f);
std::optional<Family> family_from_string(std::string_view name);

// Where a generator puts the start (docs/formats.md, "Families").
enum class StartPlacement {
  corner,  // a corner of the grid, as in the paper's Fig. 4 (the default)
  border,  // a random cell of the grid's border
  random,  // a random location, the interior included
};
const char* to_string(StartPlacement placement);
std::optional<StartPlacement> start_placement_from_string(std::string_view name);

struct GeneratorOptions {
  std::uint32_t size = 10;  // n: the grid is n x n
  std::uint64_t seed = 1;   // the random families are a function of all these options
  Height max_height = 7;    // the random families use heights 1..max_height
  // terrain and castle: the fraction of locations turned into holes or moved to make cliffs
  // (0 <= holes <= 0.5; in a castle, of the rubble outside the moat).
  double holes = 0.05;
  // How many exits, always where an exit can be: never between two locations (Property 2).
  // On the full squares of flat, random-buildable and random-unbuildable these are the corners,
  // on rafts the corners the rafts reach; terrain and castle put them on the border and make the
  // next border cell a hole where needed.
  std::uint32_t exits = 1;
  StartPlacement start = StartPlacement::corner;
  // castle only: bridges across the moat (0..3); nothing: drawn from the seed (1..3).
  std::optional<std::uint32_t> bridges = std::nullopt;
};

struct GeneratedStructure {
  Structure structure;
  std::optional<Map> witness;      // a valid map, for the buildable families
  std::string unbuildable_reason;  // the certificate's reason, for the unbuildable families
  // (terrain has neither: whether it is buildable is for a complete compiler to find out)
};

// Smallest size accepted by each family.
std::uint32_t minimum_size(Family f);
// The most exits a family can place for a grid of side n and this start placement.
std::uint32_t most_exits(Family f, std::uint32_t n, StartPlacement start);

// Throws std::invalid_argument for a size below minimum_size or a max_height too small for the
// family (random families need at least 3 for their construction; rafts ignore it), and for
// terrain options out of range (holes, exits).
GeneratedStructure generate(Family family, const GeneratorOptions& options);

// The terrain family (docs/formats.md, "terrain"): smooth towers and steps raised by legal brick
// increments, then holes and cliffs at density options.holes, repaired until the traversable
// graph is connected, every location has at least two traversable neighbours and no cut vertex
// betrays unbuildability (check_biconnected finds nothing). With the start in a corner: start
// (0,0), the first exit (n-1,n-1), further exits spread along the border; otherwise start and
// exits at random border cells. generate() calls it.
GeneratedStructure generate_terrain(const GeneratorOptions& options);

// The castle family (docs/formats.md, "castle"): a keep of stepped terraces with a tower at
// each corner, inside a moat of holes crossed by options.bridges bridges, with rubble (bricks
// and holes) outside; start and exits on the border. generate() calls it.
GeneratedStructure generate_castle(const GeneratorOptions& options);

// A valid map of a full square (every cell a location, all heights equal) whose start lies
// anywhere and whose exits are corners: every row's edges point away from one split column,
// every column's away from one split row (Property 2 by construction); the splits follow the
// start's row and column, except on the four border lines, which are bent so that exactly the
// exit corners are sinks (docs/formats.md, "Several exits"). The witness of flat and
// random-buildable for placements other than Fig. 4's. Checked by the validator before it is
// returned; std::logic_error if no bending gives a valid map, std::invalid_argument if the
// structure is not such a square.
Map split_map(const Structure& square);

}  // namespace termes
