// Where the generators put the start and the exits (--start corner|border|random, --exits K), the
// witness maps of the full squares with any start and corner exits (split_map), and the castle
// family.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

bool lies_on_border(const Structure& s, Index v) {
  const Cell c = s.cell(v);
  return c.row == 0 || c.col == 0 || c.row + 1 == s.rows() || c.col + 1 == s.cols();
}

bool lies_in_corner(const Structure& s, Index v) {
  const Cell c = s.cell(v);
  return (c.row == 0 || c.row + 1 == s.rows()) && (c.col == 0 || c.col + 1 == s.cols());
}

GeneratorOptions placed_options(std::uint32_t size, std::uint64_t seed, std::uint32_t exits,
                                StartPlacement start) {
  GeneratorOptions o;
  o.size = size, o.seed = seed, o.exits = exits, o.start = start;
  return o;
}

// What every placement promises: the number of exits, each where an exit can be (not between
// two locations, no exit beside another, none the start), and the start where it was asked.
void check_placed_roles(const Structure& s, std::uint32_t exits, StartPlacement start) {
  CHECK(s.exits().size() == exits);
  CHECK_FALSE(check_exits(s));
  for (const Index e : s.exits()) {
    CHECK_FALSE(s.between_two_neighbours(e));
    CHECK_FALSE(s.is_start(e));
  }
  if (start == StartPlacement::corner) CHECK(lies_in_corner(s, s.start()));
  if (start == StartPlacement::border) CHECK(lies_on_border(s, s.start()));
}

}  // namespace

TEST_CASE("split_map: a valid map of every full square with any start and any corner exits",
          "[generators][placement]") {
  // Exhaustive for sides 2 to 7: every start cell, every non-empty set of the corners it does
  // not occupy.
  int squares = 0;
  for (std::uint32_t n = 2; n <= 7; ++n)
    for (std::uint32_t r = 0; r < n; ++r)
      for (std::uint32_t c = 0; c < n; ++c) {
        Structure base(n, n);
        for (Index i = 0; i < base.cell_count(); ++i) base.set_height(i, 1);
        const Index start = base.index(r, c);
        std::vector<Index> free;
        for (const Cell corner : {Cell{0, 0}, Cell{0, n - 1}, Cell{n - 1, n - 1}, Cell{n - 1, 0}})
          if (base.index(corner) != start) free.push_back(base.index(corner));
        for (std::uint32_t subset = 1; subset < (1u << free.size()); ++subset) {
          Structure s = base;
          s.set_start(start);
          for (std::size_t k = 0; k < free.size(); ++k)
            if ((subset >> k) & 1u) s.add_exit(free[k]);
          INFO(format_structure(s));
          // n = 2: every cell is a corner, and a start beside two exits can only send its
          // edges into them; such squares have no map at all.
          std::optional<Map> map;
          try {
            map = split_map(s);
          } catch (const std::logic_error&) {
          }
          if (map) {
            CHECK(validate_map(s, *map).valid());
          } else {
            CHECK(n == 2);
            CHECK(run_compiler(*builtin_compilers().find("exact"), s).status ==
                  CompileStatus::unbuildable);
          }
          ++squares;
        }
      }
  CHECK(squares > 1000);
  CHECK_THROWS_AS(split_map(generate(Family::terrain, {8, 1, 7}).structure), std::invalid_argument);
}

TEST_CASE("every family places the start and the exits as asked", "[generators][placement]") {
  const Compiler& exact = *builtin_compilers().find("exact");
  int witnesses = 0, proved = 0;
  for (const Family f : all_families)
    for (const StartPlacement start :
         {StartPlacement::corner, StartPlacement::border, StartPlacement::random})
      for (const std::uint32_t n : {13u, 16u, 22u}) {
        const std::uint32_t most = std::min(most_exits(f, n, start), 4u);
        for (std::uint32_t k = 1; k <= most; ++k)
          for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const GeneratorOptions o = placed_options(n, seed, k, start);
            const GeneratedStructure g = generate(f, o);
            const Structure& s = g.structure;
            INFO(fmt::format("{} start {} exits {} size {} seed {}\n{}", to_string(f),
                             to_string(start), k, n, seed, format_structure(s)));
            check_placed_roles(s, k, start);
            CHECK(generate(f, o).structure == s);  // deterministic
            if (g.witness) {
              CHECK(validate_map(s, *g.witness).valid());
              ++witnesses;
            }
            if (!g.unbuildable_reason.empty()) {
              CHECK(find_unbuildability_certificate(s));
              CHECK(run_compiler(exact, s).status == CompileStatus::unbuildable);
              ++proved;
            }
            // The families with a proof keep it in every placement.
            const bool buildable_family = f == Family::flat || f == Family::random_buildable;
            const bool unbuildable_family = f == Family::random_unbuildable || f == Family::rafts;
            CHECK(buildable_family == g.witness.has_value());
            CHECK(unbuildable_family == !g.unbuildable_reason.empty());
          }
      }
  CHECK(witnesses > 100);
  CHECK(proved > 60);
}

TEST_CASE("the placements of Fig. 4 stay what they were", "[generators][placement]") {
  // --start corner --exits 1 is the paper's placement: flat from (0,0) to (n-1,n-1), the others
  // with the start and exit in opposite corners.
  const Structure flat = generate(Family::flat, {6, 1, 7}).structure;
  CHECK(flat.start() == flat.index(0, 0));
  CHECK(flat.exits() == std::vector<Index>{flat.index(5, 5)});
  for (const Family f : {Family::random_buildable, Family::random_unbuildable, Family::rafts}) {
    const Structure s = generate(f, {12, 4, 7}).structure;
    const Cell a = s.cell(s.start()), b = s.cell(s.exits().front());
    CHECK(a.row + b.row == 11);
    CHECK(a.col + b.col == 11);
  }
  // Asking for more exits than a family has room for says how many it has and why.
  CHECK_THROWS_WITH(generate(Family::flat, placed_options(8, 1, 4, StartPlacement::corner)),
                    Catch::Contains("at most 3 exits") && Catch::Contains("corners"));
  CHECK_THROWS_WITH(generate(Family::rafts, placed_options(8, 1, 2, StartPlacement::corner)),
                    Catch::Contains("at most 1 exit") && Catch::Contains("rafts"));
  CHECK(start_placement_from_string("border") == StartPlacement::border);
  CHECK_FALSE(start_placement_from_string("middle"));
}

TEST_CASE("castle: a keep in a moat of holes, crossed by the bridges asked for",
          "[generators][castle]") {
  const Compiler& exact = *builtin_compilers().find("exact");
  int buildable = 0, unbuildable = 0;
  for (std::uint32_t bridges = 0; bridges <= 3; ++bridges)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      GeneratorOptions o;
      o.size = 24, o.seed = seed, o.bridges = bridges, o.holes = 0.03;
      const GeneratedStructure g = generate(Family::castle, o);
      const Structure& s = g.structure;
      INFO(fmt::format("bridges {} seed {}\n{}", bridges, seed, format_structure(s)));
      CHECK_FALSE(g.witness);
      check_placed_roles(s, 1, StartPlacement::corner);
      // The keep: the locations not joined to the start's side of the moat when the bridges are
      // left out. Without bridges nothing joins them, so the keep is exactly what the start
      // cannot reach.
      const std::vector<std::uint8_t> reached = reachable_from(LocationGraph(s), s.start());
      std::size_t unreached = 0;
      for (Index v = 0; v < s.cell_count(); ++v) unreached += s.is_location(v) && !reached[v];
      CHECK((bridges == 0) == (unreached > 0));
      Height high = 0;
      for (const Height h : s.heights()) high = std::max(high, h);
      CHECK(high >= 4);  // towers above the terraces
      const CompileResult r = run_compiler(exact, s);
      REQUIRE(r.status != CompileStatus::undecided);
      // No bridge: the keep cannot be reached; one bridge: it is a cut vertex.
      if (bridges <= 1) CHECK(r.status == CompileStatus::unbuildable);
      (r.status == CompileStatus::map ? buildable : unbuildable) += 1;
    }
  CHECK(unbuildable >= 12);
  // Castles must not all be hopeless: some with two or three bridges have a map.
  CHECK(buildable > 0);
  GeneratorOptions bad;
  bad.size = 24, bad.bridges = 4;
  CHECK_THROWS_WITH(generate(Family::castle, bad), Catch::Contains("--bridges"));
  bad.bridges = 1, bad.size = 10;
  CHECK_THROWS_WITH(generate(Family::castle, bad), Catch::Contains("--size"));
}
