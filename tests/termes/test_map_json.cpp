// The map JSON format termes-map/1 (docs/formats.md, "Maps"): round trips and every error path.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/ascii_picture.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

const char* const contract_example = R"({ "format": "termes-map/1",
  "rows": 4, "cols": 4,
  "heights": [[1,1,2,2],[1,1,3,3],[0,1,1,3],[2,1,1,2]],
  "start": [0,1], "exits": [[0,3]],
  "edges": [[0,1,0,2], [0,2,0,3]],
  "probabilities": [[0,1,0,2,0.5]] })";

InputError map_error(const std::string& text) {
  try {
    parse_map_json(text, "map.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError for:\n" << text);
  throw std::logic_error("unreachable");
}

std::string with(const std::string& field_and_value) {
  return R"({ "format": "termes-map/1", "heights": [[1,1],[1,1]], "start": [0,0],
  "exits": [[1,1]], )" +
         field_and_value + " }";
}

}  // namespace

TEST_CASE("the contract's example map is read", "[json]") {
  const MapFile file = parse_map_json(contract_example, "example.json");
  const Structure& s = file.structure;
  CHECK(s.rows() == 4);
  CHECK(s.height(s.index(1, 2)) == 3);
  CHECK_FALSE(s.is_location(s.index(2, 0)));
  CHECK(s.start() == s.index(0, 1));
  CHECK(file.map.points(s.index(0, 1), s.index(0, 2)));
  CHECK(file.map.points(s.index(0, 2), s.index(0, 3)));
  CHECK_FALSE(file.map.is_directed(s.index(1, 1), s.index(1, 2)));
  CHECK(file.map.probability(s.index(0, 1), s.index(0, 2)) == 0.5);
}

TEST_CASE("write_map_json and parse_map_json round-trip maps and probabilities", "[json]") {
  const GeneratedStructure g = generate(Family::random_buildable, {9, 4, 7});
  Map map = *g.witness;
  // Every third traversable edge without a probability, and steep edges with one: a file says
  // which edges have one, and reading it again says the same (Map::operator== compares both).
  std::size_t pairs = 0, steep = 0;
  for_each_adjacent_pair(g.structure, [&](Index a, Index b) {
    const bool traversable = g.structure.traversable(a, b);
    steep += !traversable;
    if (++pairs % 3 == 0 && traversable) return;
    if (map.points(a, b))
      map.set_probability(a, b, traversable ? 0.25 : 0.5);
    else
      map.set_probability(b, a, traversable ? 0.75 : 0.5);
  });
  REQUIRE(steep > 0);
  const std::string text = format_map_json(g.structure, map, {{"compiler", "test"}, {"nodes", 3}});
  const MapFile back = parse_map_json(text, "x.json");
  CHECK(back.structure == g.structure);
  CHECK(back.map == map);
  CHECK_NOTHROW(require_same_structure(back, g.structure, "x.json"));
}

TEST_CASE("an edge given both ways is kept as conflicting for the validator", "[json]") {
  const MapFile file = parse_map_json(
      with(R"("edges": [[0,0,0,1],[0,1,0,0],[0,0,1,0],[0,1,1,1],[1,0,1,1]])"), "m.json");
  const Structure& s = file.structure;
  CHECK(file.map.is_conflicting(s.index(0, 0), s.index(0, 1)));
  const ValidationReport report = validate_map(s, file.map);
  CHECK(report.counts[0] == 1);
  CHECK_THAT(report.lines().front(), Catch::StartsWith("property 0 at (0,0)"));
  CHECK_THAT(report.lines().front(), Catch::Contains("both directions"));
  // ...and written back in both directions.
  CHECK(parse_map_json(format_map_json(s, file.map), "again.json").map == file.map);
}

TEST_CASE("extra fields of any shape are ignored", "[json]") {
  const MapFile file = parse_map_json(
      with(R"("compiler": "exact", "statistics": {"nodes": [1, {"a": null}], "ok": true},
              "edges": [[0,0,0,1]])"),
      "m.json");
  CHECK(file.map.points(0, 1));
}

TEST_CASE("malformed map files are reported as FILE:LINE:COL", "[json][errors]") {
  struct Case {
    std::string text;
    std::size_t line, column;
    const char* fragment;
  };
  const Case cases[] = {
      {"", 1, 1, "malformed JSON"},
      {"{ \"format\": \"termes-map/1\",\n  \"rows\": 1,, }", 2, 13, "malformed JSON"},
      {"[1, 2]", 1, 1, "expected a JSON object"},
      {"{ \"format\": \"termes-map/2\" }", 1, 13, "unknown format"},
      {"{ \"heights\": [[1]] }", 1, 20, "\"format\""},
      {with(R"("edges": [[0,0,1,1]])"), 2, 31, "not 4-adjacent"},
      {with(R"("edges": [[0,0,0,5]])"), 2, 31, "(0,5) is not a location"},
      {with(R"("edges": [[0,0,0]])"), 2, 31, "expected 4 numbers"},
      {with(R"("edges": [[0,0,0,-1]])"), 2, 38, "row or column number"},
      {with(R"("edges": [[0,0,0,"1"]])"), 2, 38, "found a string"},
      {with(R"("edges": {"a": 1})"), 2, 30, "found an object"},
      {with(R"("edges": [[[0]]])"), 2, 32, "nested list"},
      {with(R"("edges": [], "edges": [])"), 2, 34, "given twice"},
      {with(R"("edges": [[0,0,0,1]], "probabilities": [[0,0,0,1,1.5]])"), 2, 70, "probability"},
      {with(R"("edges": [[0,0,0,1]], "probabilities": [[0,1,0,0,0.5]])"), 2, 61, "no such edge"},
      {R"({ "format": "termes-map/1", "heights": [[1,1],[1]], "start": [0,0], "exits": [[1,1]], "edges": [] })",
       1, 47, "the first row has 2"},
      {R"({ "format": "termes-map/1", "rows": 3, "heights": [[1,1],[1,1]], "start": [0,0], "exits": [[1,1]], "edges": [] })",
       1, 37, "\"rows\" is 3"},
      {R"({ "format": "termes-map/1", "heights": [[1,0],[1,1]], "start": [0,1], "exits": [[1,1]], "edges": [] })",
       1, 64, "start (0,1) is not a location"},
      {R"({ "format": "termes-map/1", "heights": [[1,1],[1,1]], "start": [0,0], "exits": [[0,0]], "edges": [] })",
       1, 81, "also the start"},
      {R"({ "format": "termes-map/1", "heights": [[1,1],[1,1]], "start": [0,0], "exits": [[1,1]] })",
       1, 88, "\"edges\""},
      {R"({ "format": "termes-map/1", "heights": [[1,1],[1,1]], "start": [0,0], "edges": [] })", 1,
       83, "\"exits\""},
      {R"({ "format": "termes-map/1", "heights": [[1,2000000]], "start": [0,0], "exits": [[0,1]], "edges": [] })",
       1, 44, "expected a height"},
  };
  for (const Case& c : cases) {
    INFO("input: " << c.text);
    const InputError e = map_error(c.text);
    CHECK(e.file() == "map.json");
    CHECK_THAT(e.message(), Catch::Contains(c.fragment));
    CHECK(e.line() == c.line);
    CHECK(e.column() == c.column);
  }
}

TEST_CASE("require_same_structure names the first difference", "[json][errors]") {
  const MapFile file = parse_map_json(with(R"("edges": [])"), "m.json");
  Structure other = file.structure;
  other.set_height(other.index(0, 1), 2);
  try {
    require_same_structure(file, other, "m.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.message(), Catch::Contains("height at (0,1) is 1 in the map, 2 in the structure"));
  }
  Structure moved_start = file.structure;
  moved_start.set_start(moved_start.index(1, 0));
  CHECK_THROWS_AS(require_same_structure(file, moved_start, "m.json"), InputError);
}
