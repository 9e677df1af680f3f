// The one validator (docs/formats.md, "What a valid map is") on hand-made maps: valid ones, and maps that break
// exactly one property, each reported at the right location.
#include <catch2/catch.hpp>

#include "support/ascii_picture.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"
#include "termes/model/validator.hpp"

using namespace termes;
using termes::testing::parse_picture;

namespace {

// The properties with at least one violation.
std::vector<int> violated(const ValidationReport& report) {
  std::vector<int> out;
  for (std::size_t p = 0; p < property_count; ++p)
    if (report.counts[p] > 0) out.push_back(static_cast<int>(p));
  return out;
}

bool reported_at(const ValidationReport& report, Property p, Cell cell) {
  for (const Violation& v : report.violations)
    if (v.property == p && v.locations.front() == cell) return true;
  return false;
}

}  // namespace

TEST_CASE("the paper's Fig. 3 setting: a 3 x 3 square, start (0,0), exit (2,2)", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1
    v    v   v
    1  > 1 > 1
    v    v   v
    1  > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(report.valid());
  CHECK(report.summary() == "valid map");
  CHECK(report.lines().empty());
}

TEST_CASE("the bundled example with its hand-made map is valid", "[validator]") {
  const Structure s = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/developers.txt");
  const MapFile file = read_map_file(TERMES_SOURCE_DIR "/docs/examples/developers-map.json");
  REQUIRE_NOTHROW(require_same_structure(file, s, "developers-map.json"));
  CHECK(validate_map(s, file.map).valid());
}

TEST_CASE("property 0: an edge without direction, or with both", "[validator]") {
  for (const char* symbol : {"?", "!"}) {
    const auto [s, map] = parse_picture(std::string(R"(
      1S > 1 > 1
      v    v   v
      1  > 1 )") + symbol + R"( 1
      v    v   v
      1  > 1 > 1E)");
    const ValidationReport report = validate_map(s, map);
    CHECK(violated(report) == std::vector<int>{0});
    CHECK(report.counts[0] == 1);
    CHECK(reported_at(report, Property::every_edge_directed, {1, 1}));
    CHECK_THAT(report.lines().front(),
               Catch::StartsWith("property 0 at (1,1): the edge to its neighbour (1,2)"));
  }
}

TEST_CASE("property 1: a directed cycle is reported with its locations in order", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1 > 1
    v    ^   v   v
    1  > 1 > 1 > 1
    v    ^   v   v
    1  < 1 < 1 > 1
    v    v   v   v
    1  > 1 > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  REQUIRE(violated(report) == std::vector<int>{1});
  const Violation& v = report.violations.front();
  // The map has two cycles through (1,1) -> (1,2); whichever is reported must be a cycle.
  REQUIRE(v.locations.size() >= 4);
  for (std::size_t k = 0; k < v.locations.size(); ++k) {
    const Cell from = v.locations[k], to = v.locations[(k + 1) % v.locations.size()];
    CHECK(map.points(s.index(from), s.index(to)));
  }
  CHECK_THAT(v.message, Catch::Contains("directed cycle"));
}

TEST_CASE("property 2: inputs from both west and east, or north and south", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1
    v    v   v
    1  > 1 < 1
    v    v   v
    1  > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(violated(report) == std::vector<int>{2});
  CHECK(report.counts[2] == 1);
  CHECK(reported_at(report, Property::no_opposing_inputs, {1, 1}));
  CHECK_THAT(report.lines().front(),
             Catch::Contains("west neighbour (1,0) and its east neighbour (1,2)"));

  const auto [s2, map2] = parse_picture(R"(
    1S > 1 > 1
    v    v   v
    1  > 1 > 1
    v    ^   v
    1  > 1 > 1E)");
  const ValidationReport vertical = validate_map(s2, map2);
  CHECK(vertical.counts[2] == 1);
  CHECK(reported_at(vertical, Property::no_opposing_inputs, {1, 1}));
}

TEST_CASE("property 3: locations that cannot reach an exit along traversable edges",
          "[validator]") {
  // (1,2) is a dead end: its only output leads to the exit but is too steep (2 -> 4).
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1
    v    v   v
    1  > 1 > 2
    v    v   v
    2  > 3 > 4E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(violated(report) == std::vector<int>{3});
  CHECK(report.counts[3] == 4);
  for (const Cell c : {Cell{0, 1}, Cell{0, 2}, Cell{1, 1}, Cell{1, 2}})
    CHECK(reported_at(report, Property::reaches_exit, c));
}

TEST_CASE("property 4: locations the start cannot reach along traversable edges", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 3 > 2
    v    v   v
    1  > 2 > 1
    v    v   v
    1  > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(violated(report) == std::vector<int>{4});
  CHECK(report.counts[4] == 2);
  CHECK(reported_at(report, Property::reached_from_start, {0, 1}));
  CHECK(reported_at(report, Property::reached_from_start, {0, 2}));
}

TEST_CASE("property 5: an exit that sends", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1E
    v    v   v
    1  > 1 > 1
    v    v   v
    1  > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(violated(report) == std::vector<int>{5});
  CHECK(reported_at(report, Property::start_and_exit_roles, {0, 2}));
  CHECK_THAT(report.lines().front(), Catch::Contains("outgoing edge to (1,2)"));
}

TEST_CASE("property 5: a start that receives (which also closes a cycle)", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S < 1 > 1
    v    ^   v
    1  > 1 > 1
    v    v   v
    1  > 1 > 1E)");
  const ValidationReport report = validate_map(s, map);
  CHECK(report.counts[5] == 1);
  CHECK(reported_at(report, Property::start_and_exit_roles, {0, 0}));
  CHECK(report.counts[1] == 1);  // a start reaching everything that receives is on a cycle
}

TEST_CASE("holes split edges: no edge is expected next to a hole", "[validator]") {
  const auto [s, map] = parse_picture(R"(
    1S > 1 > 1
    v    .   v
    1    .   1
    v    .   v
    1  > 1 > 1E)");
  CHECK(validate_map(s, map).valid());
}

TEST_CASE("listing is capped per property but everything is counted", "[validator]") {
  const GeneratedStructure g = generate(Family::flat, {30, 1, 7});
  const Map empty(g.structure);  // no edge has a direction
  ValidationOptions options;
  options.max_listed_per_property = 5;
  const ValidationReport report = validate_map(g.structure, empty, options);
  CHECK(report.counts[0] == 2 * 30 * 29);
  std::size_t listed_zero = 0;
  for (const Violation& v : report.violations)
    listed_zero += v.property == Property::every_edge_directed;
  CHECK(listed_zero == 5);
  CHECK_THAT(report.summary(), Catch::StartsWith("invalid map: "));
}

TEST_CASE("every witness map of the generators is valid", "[validator][generators]") {
  for (const Family f : {Family::flat, Family::random_buildable})
    for (const std::uint32_t n : {2u, 3u, 7u, 20u, 64u})
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        INFO(to_string(f) << " n=" << n << " seed=" << seed);
        const GeneratedStructure g = generate(f, {n, seed, 7});
        REQUIRE(g.witness);
        const ValidationReport report = validate_map(g.structure, *g.witness);
        INFO(report.summary() << (report.valid() ? "" : report.lines(1).front()));
        CHECK(report.valid());
      }
}

namespace {

// An independent, deliberately naive checker: reachability by repeated relaxation over all
// pairs (cubic), used to cross-check the linear-time validator on small random maps.
struct NaiveVerdict {
  std::array<std::uint64_t, property_count> counts{};
};

NaiveVerdict naive_validate(const Structure& s, const Map& m) {
  NaiveVerdict v;
  const std::size_t n = s.cell_count();
  std::vector<std::vector<char>> any(n, std::vector<char>(n, 0)), trav(n, std::vector<char>(n, 0));
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    if (!m.is_directed(a, b)) ++v.counts[0];
    for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}})
      if (m.points(x, y)) any[x][y] = 1, trav[x][y] = s.traversable(x, y);
  });
  for (auto* closure : {&any, &trav})  // Warshall's transitive closure
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if ((*closure)[i][k])
          for (std::size_t j = 0; j < n; ++j)
            if ((*closure)[k][j]) (*closure)[i][j] = 1;
  bool cycle = false;
  for (std::size_t i = 0; i < n; ++i) cycle = cycle || any[i][i];
  v.counts[1] = cycle ? 1 : 0;
  for (Index i = 0; i < n; ++i) {
    if (!s.is_location(i)) continue;
    const auto in = [&](Direction d) {
      const Index nb = s.neighbour(i, d);
      return nb != no_index && m.points(nb, i);
    };
    v.counts[2] += (in(Direction::west) && in(Direction::east)) +
                   (in(Direction::north) && in(Direction::south));
    bool reaches_exit = s.is_exit(i);
    for (const Index e : s.exits()) reaches_exit = reaches_exit || trav[i][e];
    v.counts[3] += !reaches_exit;
    v.counts[4] += !(i == s.start() || trav[s.start()][i]);
    for (const Direction d : all_directions) {
      const Index nb = s.neighbour(i, d);
      if (nb == no_index) continue;
      v.counts[5] += (s.is_start(i) && m.points(nb, i)) + (s.is_exit(i) && m.points(i, nb));
    }
  }
  return v;
}

}  // namespace

TEST_CASE("the validator agrees with a naive checker on random small maps", "[validator]") {
  Random random(2024);
  int valid_seen = 0;
  for (int round = 0; round < 3000; ++round) {
    const std::uint32_t rows = 1 + static_cast<std::uint32_t>(random.below(4));
    const std::uint32_t cols = 1 + static_cast<std::uint32_t>(random.below(5));  // one column too
    Structure s(rows, cols);
    for (Index i = 0; i < s.cell_count(); ++i)
      s.set_height(i, random.below(6) == 0 ? 0 : static_cast<Height>(1 + random.below(3)));
    std::vector<Index> locations;
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) locations.push_back(i);
    if (locations.size() < 2) continue;
    s.set_start(locations[random.below(locations.size())]);
    for (int e = 0; e < 1 + static_cast<int>(random.below(2)); ++e) {
      const Index x = locations[random.below(locations.size())];
      if (!s.is_start(x)) s.add_exit(x);
    }
    if (s.exits().empty()) continue;
    // Mostly the east/south orientation with a few random changes, so valid maps occur too.
    Map m(s);
    for_each_adjacent_pair(s, [&](Index a, Index b) {
      const auto roll = random.below(10);
      if (roll == 0) return;  // undirected
      if (roll == 1)
        m.set_edge(b, a), m.set_edge(a, b);  // conflicting
      else if (roll < 4)
        m.set_edge(b, a);
      else
        m.set_edge(a, b);
    });
    const ValidationReport report = validate_map(s, m);
    const NaiveVerdict naive = naive_validate(s, m);
    INFO(format_structure(s));
    CHECK(report.counts[0] == naive.counts[0]);
    CHECK((report.counts[1] > 0) == (naive.counts[1] > 0));
    CHECK(report.counts[2] == naive.counts[2]);
    CHECK(report.counts[3] == naive.counts[3]);
    CHECK(report.counts[4] == naive.counts[4]);
    CHECK(report.counts[5] == naive.counts[5]);
    valid_seen += report.valid();
  }
  CHECK(valid_seen > 10);  // the sample exercises valid maps as well as invalid ones
}
