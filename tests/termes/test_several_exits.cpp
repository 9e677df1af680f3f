// Several exits (fact 9 of docs/compilers.md, "Several exits"): with every exit on the outer
// face, the face encoding states the single-exit switch bound on every inner face, "only exits
// are sinks of the outer walk", and the start-rectangle clauses. Checked here against brute
// force over every orientation of small structures with 2-4 exits: every valid map is a model of
// the encoding (so no clause excludes a valid map), and the verdicts of `sat`, with and without
// the implied clauses, are the brute force's.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "support/random_structure.hpp"
#include "termes/compilers/exact/map_sat_encoding.hpp"
#include "termes/compilers/exact/sat_solver.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/location_graph_faces.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

const Compiler& face_encoding_compiler() { return *builtin_compilers().find("sat"); }

// Every valid map of `s`, found by trying every orientation of its location graph that gives the
// start only outgoing and the exits only incoming edges (the other orientations violate
// Property 5) and asking the shared validator; nothing if that is more than 2^max_free.
std::optional<std::vector<Map>> every_valid_map(const Structure& s, std::size_t max_free = 14) {
  std::vector<std::pair<Index, Index>> free;
  Map roles(s);
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    if (s.is_start(a) || s.is_exit(b))
      roles.set_edge(a, b);
    else if (s.is_start(b) || s.is_exit(a))
      roles.set_edge(b, a);
    else
      free.emplace_back(a, b);
  });
  if (free.size() > max_free) return std::nullopt;
  std::vector<Map> valid;
  for (std::uint32_t bits = 0; bits < (1u << free.size()); ++bits) {
    Map map = roles;
    for (std::size_t e = 0; e < free.size(); ++e) {
      const auto [a, b] = free[e];
      (bits >> e) & 1u ? map.set_edge(a, b) : map.set_edge(b, a);
    }
    if (validate_map(s, map).valid()) valid.push_back(std::move(map));
  }
  return valid;
}

// A structure on a rows x cols grid (heights 1 and 2, a 3 now and then, holes 1 in hole_odds)
// with the start on the border and `exits` exits at border cells that can be exits (not between
// two locations), or nothing if the draw has too few such cells. Mostly low steps, so that
// about half of them are buildable.
std::optional<Structure> draw_border_roles(Random& random, std::uint32_t rows, std::uint32_t cols,
                                           std::uint32_t hole_odds, std::size_t exits) {
  Structure s(rows, cols);
  std::vector<Index> locations;
  for (Index i = 0; i < s.cell_count(); ++i) {
    if (random.below(hole_odds) == 0) continue;
    const std::uint64_t roll = random.below(8);
    s.set_height(i, roll < 6 ? 1 : roll < 7 ? 2 : 3);
    locations.push_back(i);
  }
  std::vector<Index> border;
  for (const Index v : locations) {
    const Cell c = s.cell(v);
    if (c.row == 0 || c.col == 0 || c.row + 1 == rows || c.col + 1 == cols) border.push_back(v);
  }
  if (border.size() < exits + 1) return std::nullopt;
  const Index start = border[random.below(border.size())];
  s.set_start(start);
  std::vector<Index> candidates;
  for (const Index v : border)
    if (v != start && !s.between_two_neighbours(v)) candidates.push_back(v);
  if (candidates.size() < exits) return std::nullopt;
  for (std::size_t k = 0; k < exits; ++k) {
    std::swap(candidates[k], candidates[k + random.below(candidates.size() - k)]);
    s.add_exit(candidates[k]);
  }
  return s;
}

// Whether `map` satisfies the encoding of `s` with `options`: the clauses, with the edge
// variables fixed to the map by assumptions (the auxiliaries are the solver's to choose).
bool is_model(const Structure& s, const MapSatEncodingOptions& options, const Map& map) {
  MapSatEncoding encoding(s, options);
  SatSolver solver(nullptr);
  solver.reserve(encoding.variable_count());
  REQUIRE(encoding.write(solver));
  encoding.write_rectangles(solver);  // nothing unless they apply (and were deferred)
  std::vector<Literal> assumptions;
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    assumptions.push_back(encoding.points(map.points(a, b) ? a : b, map.points(a, b) ? b : a));
  });
  return solver.solve(assumptions) == SatSolver::Outcome::satisfiable;
}

}  // namespace

TEST_CASE("fact 9: every valid map with 2-4 exits on the outer face is a model of the encoding",
          "[sat][exits]") {
  Random random(9);
  MapSatEncodingOptions implied;  // the defaults: switch bounds, rectangles written at once
  implied.start_rectangles = true;
  int structures = 0, buildable = 0, unbuildable = 0, on_outer_face = 0, maps = 0, rectangles = 0;
  for (int draw = 0; draw < 1000; ++draw) {
    const std::uint32_t rows = 3 + static_cast<std::uint32_t>(random.below(2));
    const std::uint32_t cols = 3 + static_cast<std::uint32_t>(random.below(3));
    const std::size_t exits = 2 + random.below(3);
    const auto drawn = draw_border_roles(random, rows, cols, 10, exits);
    if (!drawn) continue;
    const Structure& s = *drawn;
    if (!structure_problem(s).empty()) continue;
    const auto enumerated = every_valid_map(s);
    if (!enumerated) continue;
    const std::vector<Map>& valid = *enumerated;
    INFO(format_structure(s));
    MapSatEncoding probe(s, implied);
    on_outer_face += probe.exits_on_outer_face();
    rectangles += probe.rectangles_apply();
    MapSatEncodingOptions traversable = implied;  // also on the faces of T
    traversable.traversable_faces = true;
    for (const Map& map : valid) {
      REQUIRE(is_model(s, implied, map));
      REQUIRE(is_model(s, traversable, map));
      ++maps;
    }
    // The verdicts: sat with its defaults, with the rectangles at once, and with no implied
    // clause at all, against the brute force (run_compiler validates every map).
    for (const auto& [name, value] : {std::pair{"rectangles", "deferred"},
                                      {"rectangles", "at-once"},
                                      {"implied", "traversable-faces"},
                                      {"implied", "none"}}) {
      CompileOptions options;
      options.parameters.emplace("explain-seconds", "0");
      options.parameters.emplace(name, value);
      if (std::string_view(name) == "implied") options.parameters.emplace("rectangles", "off");
      const CompileResult r = run_compiler(face_encoding_compiler(), s, options);
      CHECK(r.status == (valid.empty() ? CompileStatus::unbuildable : CompileStatus::map));
    }
    ++structures;
    (valid.empty() ? unbuildable : buildable) += 1;
  }
  // The draws must exercise both verdicts, and mostly the case fact 9 is about.
  CHECK(structures > 600);
  CHECK(buildable > 80);
  CHECK(unbuildable > 400);
  CHECK(on_outer_face > structures * 3 / 4);
  CHECK(rectangles == on_outer_face);
  CHECK(maps > 600);
}

TEST_CASE("fact 9 bounds inner faces by one rising angle only when every exit is on the outer face",
          "[sat][exits]") {
  // An exit between two inner holes: not on the outer face, so the encoding keeps the weaker "at
  // most k rising angles" per face and no rectangle clauses, and still decides right.
  const Structure inside = parse_structure(
      "1S 1 1  1\n"
      "1  1 .  1\n"
      "1  . 1E 1\n"
      "1  1 1  1E\n",
      "inside");
  MapSatEncoding encoding(inside);
  CHECK_FALSE(encoding.exits_on_outer_face());
  CHECK_FALSE(encoding.rectangles_apply());
  const std::vector<Map> valid = every_valid_map(inside).value();
  CompileOptions options;
  options.parameters.emplace("explain-seconds", "0");
  CHECK(run_compiler(face_encoding_compiler(), inside, options).status ==
        (valid.empty() ? CompileStatus::unbuildable : CompileStatus::map));
  for (const Map& map : valid) CHECK(is_model(inside, {}, map));

  // Two exits in corners of the border: fact 9 applies.
  const Structure border = parse_structure(
      "1S 1 1E\n"
      "1  1 1\n"
      "1  1 1\n"
      "1  1 1E\n",
      "border");
  MapSatEncoding on_border(border);
  CHECK(on_border.exits_on_outer_face());
  CHECK(on_border.rectangles_apply());
  const std::vector<Map> border_maps = every_valid_map(border).value();
  REQUIRE_FALSE(border_maps.empty());
  for (const Map& map : border_maps) CHECK(is_model(border, {}, map));
}
