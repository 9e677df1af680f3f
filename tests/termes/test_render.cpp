// ASCII and SVG pictures.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "support/ascii_picture.hpp"
#include "support/text_search.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"

using namespace termes;
using termes::testing::count_occurrences;
using termes::testing::parse_picture;

TEST_CASE("ASCII: the bundled example with its hand-made map", "[render]") {
  const Structure s = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/developers.txt");
  const MapFile file = read_map_file(TERMES_SOURCE_DIR "/docs/examples/developers-map.json");
  RenderOptions options;
  options.map = &file.map;
  CHECK(render_ascii(s, options) ==
        "1  < 1S > 2  > 2E\n"
        "v    v    v    ^\n"
        "1  > 1 => 3  > 3\n"
        "v    v   :v:   ^\n"
        "1  > 1  > 1 => 3\n"
        "v    v    v    ^\n"
        "2  > 1  > 1  > 2\n");
}

TEST_CASE("ASCII without a map draws steep edges as walls and stars highlights", "[render]") {
  const Structure s = parse_structure("1S 3 .\n1 1 1E\n", "x");
  RenderOptions options;
  options.highlighted = {s.index(1, 1)};
  CHECK(render_ascii(s, options) ==
        "1S | 3    .\n"
        "    ---\n"
        "1    1*   1E\n");
}

TEST_CASE("ASCII pictures read back as the same structure and map", "[render]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const GeneratedStructure g = generate(Family::random_buildable, {7, seed, 12});
    RenderOptions options;
    options.map = &*g.witness;
    const auto picture = parse_picture(render_ascii(g.structure, options));
    CHECK(picture.structure == g.structure);
    CHECK(picture.map == *g.witness);
  }
}

TEST_CASE("SVG: one square per location, one arrow per edge, steep arrows dashed", "[render]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 3
    v    v   ^
    1  > 2 > 3E)");
  RenderOptions options;
  options.map = &map;
  options.title = "a <small> & test";
  const std::string svg = render_svg(s, options);
  CHECK_THAT(svg, Catch::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_THAT(svg, Catch::EndsWith("</svg>\n"));
  const std::string grid = svg.substr(0, svg.find("<g class=\"legend\""));
  CHECK(count_occurrences(grid, "<rect x=") == 6);
  CHECK(count_occurrences(grid, "marker-end=") == 7);
  CHECK(count_occurrences(grid, "class=\"steep\"") == 1);  // (0,1) -> (0,2) climbs from 1 to 3
  CHECK_THAT(svg, Catch::Contains("a &lt;small&gt; &amp; test"));
  const std::string plain = render_svg(s);
  const std::string plain_grid = plain.substr(0, plain.find("<g class=\"legend\""));
  CHECK(count_occurrences(plain_grid, "marker-end=") == 0);
  CHECK(count_occurrences(plain_grid, "class=\"wall\"") == 1);
}

namespace {
// The colours (stroke="#..." and fill="#...") used in a part of an SVG document.
std::set<std::string> colours(const std::string& svg) {
  std::set<std::string> found;
  for (const std::string attribute : {"stroke=\"#", "fill=\"#"})
    for (std::size_t at = svg.find(attribute); at != std::string::npos;
         at = svg.find(attribute, at + 1))
      found.insert(svg.substr(at + attribute.size() - 1, 7));
  return found;
}
// The number in width="N" of the <svg> element.
int svg_width(const std::string& svg) {
  const std::size_t at = svg.find("width=\"") + 7;
  return std::stoi(svg.substr(at, svg.find('"', at) - at));
}
}  // namespace

TEST_CASE("SVG: the legend names every colour of the drawing and fits a narrow structure",
          "[render]") {
  // One column: the grid is 36 pixels wide, the legend's lines much wider.
  const auto [s, map] = parse_picture(R"(
    1S
    v
    3
    ^
    1
    v
    1E)");
  Map undirected = map;
  undirected.reset_edge(s.index(2, 0), s.index(3, 0));
  for (const Map* drawn : std::initializer_list<const Map*>{nullptr, &map, &undirected}) {
    RenderOptions options;
    options.map = drawn;
    options.highlighted = {s.index(1, 0)};
    options.highlight_meaning = "where it got stuck";
    const std::string svg = render_svg(s, options);
    const std::size_t legend_at = svg.find("<g class=\"legend\"");
    REQUIRE(legend_at != std::string::npos);
    // The drawing: after the arrowheads' definitions, before the legend.
    const std::size_t drawing_at = svg.find("</defs>");
    const std::string grid = svg.substr(drawing_at, legend_at - drawing_at);
    const std::string legend = svg.substr(legend_at);
    // #888888 is the thin frame of ordinary cells, which needs no explaining.
    for (const std::string& colour : colours(grid)) {
      INFO(colour);
      if (colour != "#888888") CHECK(colours(legend).count(colour) == 1);
    }
    CHECK_THAT(legend, Catch::Contains("where it got stuck"));
    CHECK_THAT(legend, Catch::Contains("height 1 to 3"));
    CHECK_THAT(legend, Catch::Contains(drawn ? "map edge too steep" : "wall: too steep"));
    if (drawn == &undirected)
      CHECK_THAT(legend, Catch::Contains("without exactly one direction"));
    else
      CHECK_THAT(legend, !Catch::Contains("without exactly one direction"));
    // Every legend line fits: 12 px margins, a 22 px sample, about 0.6 em per character of
    // 11 px text.
    std::size_t longest = 0;
    for (std::size_t at = legend.find("<text"); at != std::string::npos;
         at = legend.find("<text", at + 1)) {
      const std::size_t begin = legend.find('>', at) + 1;
      longest = std::max(longest, legend.find("</text>", begin) - begin);
    }
    CHECK(svg_width(svg) >= 2 * 12 + 22 + static_cast<int>(longest * 11 * 6 / 10));
    CHECK(svg_width(svg) > 36 + 2 * 12);
  }
}
