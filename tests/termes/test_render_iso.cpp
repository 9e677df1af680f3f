// Isometric pictures (termes/io/render_iso.hpp).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "support/ascii_picture.hpp"
#include "support/text_search.hpp"
#include "support/xml_check.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/render_iso.hpp"
#include "termes/io/structure_format.hpp"

using namespace termes;
using termes::testing::count_occurrences;

namespace {

// The cells of the <g data-cell="r,c"> groups in document order, with the y of their bricks.
struct DrawnCell {
  std::uint32_t row, col;
  std::vector<double> brick_y;
};
std::vector<DrawnCell> drawn_cells(const std::string& svg) {
  std::vector<DrawnCell> cells;
  const std::string group = "<g data-cell=\"", brick = "<use href=\"#brick\" x=\"";
  for (std::size_t at = svg.find(group); at != std::string::npos; at = svg.find(group, at + 1)) {
    DrawnCell cell{};
    // "r,c": short copies only, the document is megabytes long.
    const std::string row_and_col = svg.substr(at + group.size(), 24);
    std::size_t after = 0;
    cell.row = static_cast<std::uint32_t>(std::stoul(row_and_col, &after));
    cell.col = static_cast<std::uint32_t>(std::stoul(row_and_col.substr(after + 1)));
    const std::size_t end = svg.find("</g>", at);
    for (std::size_t b = svg.find(brick, at); b < end; b = svg.find(brick, b + 1)) {
      const std::size_t y = svg.find("y=\"", b) + 3;
      cell.brick_y.push_back(std::stod(svg.substr(y, 16)));
    }
    cells.push_back(cell);
  }
  return cells;
}

}  // namespace

TEST_CASE("iso layout: big bricks on small grids, a surface beyond 40 x 40, arrows up to 62 x 62",
          "[render][iso]") {
  const IsoLayout small = iso_layout(generate(Family::flat, {5, 1, 1}).structure);
  CHECK_FALSE(small.surface);
  CHECK(small.tile_width == 96);
  CHECK(small.arrows);
  const IsoLayout medium = iso_layout(generate(Family::random_buildable, {30, 1, 5}).structure);
  CHECK_FALSE(medium.surface);
  CHECK(medium.tile_width == 32);
  CHECK(medium.arrows);
  const IsoLayout large = iso_layout(generate(Family::random_buildable, {41, 1, 5}).structure);
  CHECK(large.surface);
  CHECK(large.arrows);
  const IsoLayout huge = iso_layout(generate(Family::flat, {100, 1, 1}).structure);
  CHECK(huge.surface);
  CHECK(huge.tile_width == 8);
  CHECK_FALSE(huge.arrows);
  // Very tall columns make bricks too thin to outline, whatever the grid.
  CHECK(iso_layout(parse_structure("1S 200E\n", "tall")).surface);
}

TEST_CASE("iso SVG: well formed, one brick symbol per brick, drawn back to front and upwards",
          "[render][iso]") {
  // A tall column (0,1) behind a low one (1,1): painter's order must draw (0,1) first.
  const Structure s = parse_structure("1S 4 .\n2 1 3\n. 2 1E\n", "order");
  const std::string svg = render_iso_svg(s);
  CHECK(testing::xml_problem(svg).empty());
  CHECK_FALSE(testing::xml_problem("<svg><g></svg>").empty());  // the check can fail
  CHECK_FALSE(testing::xml_problem("<svg><text>a < b</text></svg>").empty());
  CHECK_THAT(svg, Catch::Contains("data-mode=\"bricks\""));
  CHECK(count_occurrences(svg, "<use href=\"#brick\"") == s.brick_count());
  const std::vector<DrawnCell> cells = drawn_cells(svg);
  REQUIRE(cells.size() == s.location_count());
  for (std::size_t k = 1; k < cells.size(); ++k)
    CHECK(cells[k - 1].row + cells[k - 1].col <= cells[k].row + cells[k].col);
  for (const DrawnCell& cell : cells) {
    INFO("cell " << cell.row << "," << cell.col);
    CHECK(cell.brick_y.size() == s.height(s.index(cell.row, cell.col)));
    for (std::size_t k = 1; k < cell.brick_y.size(); ++k)
      CHECK(cell.brick_y[k] < cell.brick_y[k - 1]);  // each brick above the one before
  }
  // The start and the exit are lettered, once each.
  CHECK(count_occurrences(svg, ">S</text>") == 1);
  CHECK(count_occurrences(svg, ">E</text>") == 1);
}

TEST_CASE("iso SVG: the map's arrows on the top faces, steep ones dashed", "[render][iso]") {
  const auto [s, map] = testing::parse_picture(R"(
    1S > 1 > 3
    v    v   ^
    1  > 2 > 3E)");
  RenderOptions options;
  options.map = &map;
  options.title = "arrows & <bricks>";
  const std::string svg = render_iso_svg(s, options);
  CHECK(testing::xml_problem(svg).empty());
  CHECK(count_occurrences(svg, "marker-end=\"url(#arrow)\"") == 6);
  CHECK(count_occurrences(svg, "marker-end=\"url(#steep-arrow)\"") == 1);  // (0,1) -> (0,2): 1 to 3
  CHECK_THAT(svg, Catch::Contains("arrows &amp; &lt;bricks&gt;"));
  CHECK(count_occurrences(render_iso_svg(s), "marker-end=") == 0);
}

TEST_CASE("iso SVG of 100 x 100: a height-coloured surface of bounded size", "[render][iso]") {
  const GeneratedStructure g = generate(Family::random_buildable, {100, 2, 6});
  RenderOptions options;
  options.map = &*g.witness;
  const std::string svg = render_iso_svg(g.structure, options);
  CHECK(testing::xml_problem(svg).empty());
  CHECK_THAT(svg, Catch::Contains("data-mode=\"surface\""));
  CHECK(count_occurrences(svg, "<use ") == 0);
  CHECK(count_occurrences(svg, "class=\"top\"") == g.structure.location_count());
  CHECK(count_occurrences(svg, "marker-end=") == 0);  // too small for arrows: said in the legend
  CHECK_THAT(svg, Catch::Contains("arrows are left out"));
  CHECK(svg.size() < 3'000'000);
  const std::vector<DrawnCell> cells = drawn_cells(svg);
  REQUIRE(cells.size() == g.structure.location_count());
  for (std::size_t k = 1; k < cells.size(); ++k)
    REQUIRE(cells[k - 1].row + cells[k - 1].col <= cells[k].row + cells[k].col);
}

TEST_CASE("iso level colours run from blue to red", "[render][iso]") {
  CHECK(iso_level_colour(1, 6) == "#3b6fb6");
  CHECK(iso_level_colour(6, 6) == "#b8433a");
  CHECK(iso_level_colour(1, 1) == "#3b6fb6");
}
