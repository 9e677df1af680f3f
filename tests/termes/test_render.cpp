// ASCII and SVG pictures.
#include <catch2/catch.hpp>

#include "support/ascii_picture.hpp"
#include "termes/generators.hpp"
#include "termes/map_json.hpp"
#include "termes/render.hpp"
#include "termes/structure_format.hpp"

using namespace termes;
using termes::testing::parse_picture;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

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
  CHECK(count(svg, "<rect x=") == 6);
  CHECK(count(svg, "marker-end=") == 7);
  CHECK(count(svg, "class=\"steep\"") == 1);  // (0,1) -> (0,2) climbs from 1 to 3
  CHECK_THAT(svg, Catch::Contains("a &lt;small&gt; &amp; test"));
  const std::string plain = render_svg(s);
  CHECK(count(plain, "marker-end=") == 0);
  CHECK(count(plain, "class=\"wall\"") == 1);
}
