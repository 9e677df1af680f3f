// `repair`: the fewest changed locations, checked against brute force (every structure within K
// changes among the candidate heights tried with exact) on small random structures; every
// repaired structure re-checked by exact and its map by the validator.
#include <catch2/catch.hpp>

#include <functional>

#include "bfd/registry.hpp"
#include "support/random_structure.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"
#include "termes/repair/repair.hpp"

using namespace termes;

namespace {

const Compiler& exact() { return *builtin_compilers().find("exact"); }

bool buildable(const Structure& s) {
  const CompileResult r = run_compiler(exact(), s);
  REQUIRE(r.status != CompileStatus::undecided);
  return r.status == CompileStatus::map;
}

// Everything a repaired result promises, checked independently of the repair's own checks.
void check_repaired(const Structure& original, const RepairResult& result,
                    const RepairOptions& options = {}) {
  REQUIRE(result.status == RepairStatus::repaired);
  REQUIRE(result.structure);
  REQUIRE(result.map);
  const Structure& repaired = *result.structure;
  CHECK(validate_map(repaired, *result.map).valid());
  CHECK(run_compiler(exact(), repaired).status == CompileStatus::map);
  CHECK(height_changes(original, repaired) == result.changes);
  if (result.proved_fewest) CHECK(result.lower_bound == result.changes.size());
  CHECK(result.lower_bound <= result.changes.size());
  CHECK(repaired.start() == original.start());
  CHECK(repaired.exits() == original.exits());
  std::vector<std::uint8_t> keep(original.cell_count(), 0);
  for (const Index v : options.keep) keep[v] = 1;
  for (const HeightChange& change : result.changes) {
    CHECK_FALSE(keep[change.location]);
    const auto candidates = candidate_heights(original, change.location, options, keep);
    CHECK(std::find(candidates.begin(), candidates.end(), change.to) != candidates.end());
    if (change.to == 0) {  // a removal, whatever the direction
      CHECK(options.allow_remove);
      continue;
    }
    if (change.from == 0) CHECK(options.allow_add);  // an addition
    if (options.direction == HeightChangeDirection::raise) CHECK(change.to > change.from);
    if (options.direction == HeightChangeDirection::lower) CHECK(change.to < change.from);
  }
}

// Whether some structure with at most `k` changed locations, each to one of its candidate
// heights, is buildable (by exact): the brute force the repair is checked against.
bool some_repair_within(const Structure& s, std::size_t k, const RepairOptions& options) {
  std::vector<std::uint8_t> keep(s.cell_count(), 0);
  for (const Index v : options.keep) keep[v] = 1;
  std::vector<Index> changeable;
  std::vector<std::vector<Height>> alternatives(s.cell_count());
  for (Index v = 0; v < s.cell_count(); ++v) {  // holes too: allow_add gives them candidates
    auto c = candidate_heights(s, v, options, keep);
    alternatives[v].assign(c.begin() + 1, c.end());
    if (!alternatives[v].empty()) changeable.push_back(v);
  }
  Structure trial = s;
  const std::function<bool(std::size_t, std::size_t)> search = [&](std::size_t from,
                                                                   std::size_t left) {
    if (buildable(trial)) return true;
    if (left == 0) return false;
    for (std::size_t i = from; i < changeable.size(); ++i) {
      const Index v = changeable[i];
      for (const Height h : alternatives[v]) {
        trial.set_height(v, h);
        const bool found = search(i + 1, left - 1);
        trial.set_height(v, s.height(v));
        if (found) return true;
      }
    }
    return false;
  };
  return search(0, k);
}

// Heights 1..3 on a rows x cols grid with holes (1 in hole_odds), the start at the first
// location and the exit at the last in index order (which has no east or south neighbour, so it
// is never between two): small structures that are often one or two changes from buildable.
Structure random_corner_structure(Random& random, std::uint32_t rows, std::uint32_t cols,
                                  std::uint32_t hole_odds) {
  for (;;) {
    Structure s(rows, cols);
    const std::vector<Index> locations = testing::draw_random_heights(random, s, hole_odds);
    if (locations.size() < 3) continue;
    s.set_start(locations.front());
    s.add_exit(locations.back());
    return s;
  }
}

}  // namespace

TEST_CASE("repair: a buildable structure comes back unchanged", "[repair]") {
  for (const Family family : {Family::flat, Family::random_buildable}) {
    GeneratorOptions g;
    g.size = 6;
    const Structure s = generate(family, g).structure;
    INFO(to_string(family));
    const RepairResult r = repair_structure(s, {}, exact());
    check_repaired(s, r);
    CHECK(r.changes.empty());
    CHECK(*r.structure == s);
  }
}

TEST_CASE("repair: a spike one change away is repaired with exactly one change", "[repair]") {
  // A tower of 5 on level ground: no neighbour within one brick, so no robot reaches it. Only
  // its own height can be fixed with one change, and only by matching a neighbour within one
  // (1 or 2), which lies more than --max-step 2 away: the neighbour candidates find it.
  const Structure s = parse_structure("1S 1 1 1\n1 5 1 1\n1 1 1 1\n1 1 1 1E\n", "spike");
  REQUIRE_FALSE(buildable(s));
  const RepairResult r = repair_structure(s, {}, exact());
  check_repaired(s, r);
  REQUIRE(r.changes.size() == 1);
  CHECK(r.changes[0].location == s.index(1, 1));
  CHECK(r.changes[0].to <= 2);
}

TEST_CASE("repair: the paper's Fig. 1.E, a centre that needs in-between bricks", "[repair]") {
  // As in Fig. 1.E of the paper: a centre tower two bricks above the level ground around it can
  // be neither entered nor left, so the structure is unbuildable. If the centre must stay as it
  // is (--keep), robots need a way in and a way out: two neighbours raised to the in-between
  // height 2. One change cannot do it, which the repair proves with max_changes = 1.
  const Structure s = parse_structure("1S 1 1\n1 3 1\n1 1 1E\n", "fig-1e");
  REQUIRE_FALSE(buildable(s));
  const RepairResult free = repair_structure(s, {}, exact());
  check_repaired(s, free);
  REQUIRE(free.changes.size() == 1);
  CHECK(free.changes[0].location == s.index(1, 1));

  RepairOptions keep_centre;
  keep_centre.keep = {s.index(1, 1)};
  const RepairResult kept = repair_structure(s, keep_centre, exact());
  check_repaired(s, kept, keep_centre);
  REQUIRE(kept.changes.size() == 2);
  for (const HeightChange& c : kept.changes) CHECK(c.to == 2);

  keep_centre.max_changes = 1;
  const RepairResult none = repair_structure(s, keep_centre, exact());
  CHECK(none.status == RepairStatus::none_within_limit);
  CHECK(none.lower_bound == 2);
  CHECK_FALSE(some_repair_within(s, 1, keep_centre));
}

TEST_CASE("repair: fewest changes and 'none within K' agree with brute force", "[repair]") {
  Random random(18);
  int repaired = 0, none = 0, unbuildable_seen = 0;
  for (int trial = 0; trial < 400 && unbuildable_seen < 30; ++trial) {
    const Structure s = random_corner_structure(random, 3, 3, 6);
    if (!structure_problem(s).empty() || buildable(s)) continue;
    ++unbuildable_seen;
    RepairOptions options;
    options.max_changes = 1;
    options.direction = trial % 3 == 0   ? HeightChangeDirection::raise
                        : trial % 3 == 1 ? HeightChangeDirection::lower
                                         : HeightChangeDirection::any;
    INFO(format_structure(s) << "direction " << to_string(options.direction));
    const RepairResult r = repair_structure(s, options, exact());
    REQUIRE(r.status != RepairStatus::undecided);
    options.search = RepairSearch::linear;
    const RepairResult linear = repair_structure(s, options, exact());
    CHECK(linear.status == r.status);
    CHECK(linear.lower_bound == r.lower_bound);
    if (r.status == RepairStatus::repaired) {
      ++repaired;
      check_repaired(s, r, options);
      CHECK(r.changes.size() == 1);  // the input itself is unbuildable
    } else {
      ++none;
      CHECK_FALSE(some_repair_within(s, 1, options));
      // With one change the candidates miss nothing (docs/compilers.md, "repair"): no height
      // at all, within the direction, makes a single changed location enough.
      for (Index v = 0; v < s.cell_count(); ++v) {
        if (!s.is_location(v) || s.is_start(v) || s.is_exit(v)) continue;
        for (Height h = 1; h <= 8; ++h) {
          if (h == s.height(v) ||
              (options.direction == HeightChangeDirection::raise && h < s.height(v)) ||
              (options.direction == HeightChangeDirection::lower && h > s.height(v)))
            continue;
          Structure changed = s;
          changed.set_height(v, h);
          CHECK_FALSE(buildable(changed));
        }
      }
    }
  }
  CHECK(unbuildable_seen == 30);
  CHECK(repaired > 0);
  CHECK(none > 0);
}

TEST_CASE("repair: two changes, cross-checked by brute force", "[repair]") {
  Random random(7);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 6; ++trial) {
    const Structure s = random_corner_structure(random, 3, 3, 0);
    if (!structure_problem(s).empty() || buildable(s)) continue;
    RepairOptions options;
    options.max_changes = 2;
    options.max_step = 1;
    options.search = trial % 2 ? RepairSearch::linear : RepairSearch::core_guided;
    const RepairResult r = repair_structure(s, options, exact());
    REQUIRE(r.status != RepairStatus::undecided);
    if (r.status == RepairStatus::repaired) {
      check_repaired(s, r, options);
      if (r.changes.size() < 2) continue;
      CHECK_FALSE(some_repair_within(s, 1, options));
    } else {
      CHECK_FALSE(some_repair_within(s, 2, options));
    }
    ++checked;
  }
  CHECK(checked == 6);
}

TEST_CASE("repair --allow-remove: removing a location is one change", "[repair]") {
  // The centre tower two bricks above level ground, with only raising allowed: two neighbours
  // must be raised to give it a way in and a way out, or the centre is removed, and the ring
  // around the new hole is buildable.
  const Structure tower = parse_structure("1S 1 1\n1 3 1\n1 1 1E\n", "test");
  RepairOptions options;
  options.direction = HeightChangeDirection::raise;
  const RepairResult raised = repair_structure(tower, options, exact());
  check_repaired(tower, raised, options);
  CHECK(raised.changes.size() == 2);
  options.allow_remove = true;
  const RepairResult removed = repair_structure(tower, options, exact());
  check_repaired(tower, removed, options);
  REQUIRE(removed.changes.size() == 1);
  CHECK(removed.changes.front() == HeightChange{tower.index(1, 1), 3, 0});
  CHECK_FALSE(removed.structure->is_location(tower.index(1, 1)));
}

TEST_CASE("repair --allow-remove: fewest changes agree with brute force, removals included",
          "[repair]") {
  // Brute force over every structure within K changes, where a change is a candidate height
  // or the removal of the location; both searches.
  Random random(23);
  int checked = 0, with_removal = 0;
  for (int trial = 0; trial < 600 && checked < 24; ++trial) {
    const Structure s = random_corner_structure(random, 3, 3, trial % 2 ? 6 : 0);
    if (!structure_problem(s).empty() || buildable(s)) continue;
    RepairOptions options;
    options.allow_remove = true;
    options.max_changes = 2;
    options.max_step = 1;
    options.direction = trial % 3 == 0 ? HeightChangeDirection::raise : HeightChangeDirection::any;
    options.search = trial % 2 ? RepairSearch::linear : RepairSearch::core_guided;
    INFO(format_structure(s) << "direction " << to_string(options.direction));
    const RepairResult r = repair_structure(s, options, exact());
    REQUIRE(r.status != RepairStatus::undecided);
    if (r.status == RepairStatus::repaired) {
      check_repaired(s, r, options);
      for (const HeightChange& change : r.changes) with_removal += change.to == 0;
      if (r.changes.size() > 1) CHECK_FALSE(some_repair_within(s, r.changes.size() - 1, options));
    } else {
      CHECK_FALSE(some_repair_within(s, 2, options));
    }
    ++checked;
  }
  CHECK(checked == 24);
  CHECK(with_removal > 0);  // removals were chosen, not only height changes
}

TEST_CASE("repair: rafts, random-unbuildable, and buildable ones with a broken location",
          "[repair]") {
  // The rafts of Fig. 4.D are unbuildable by construction (a one-cell bridge between two
  // rafts); the repair must find the fewest changes, cross-checked by brute force one below.
  for (std::uint32_t size = minimum_size(Family::rafts); size <= 9; ++size) {
    GeneratorOptions g;
    g.size = size;
    const Structure s = generate(Family::rafts, g).structure;
    REQUIRE_FALSE(buildable(s));
    INFO("rafts " << size);
    const RepairResult r = repair_structure(s, {}, exact());
    check_repaired(s, r);
    REQUIRE_FALSE(r.changes.empty());
    if (r.changes.size() <= 2) CHECK_FALSE(some_repair_within(s, r.changes.size() - 1, {}));
    RepairOptions linear;
    linear.search = RepairSearch::linear;
    CHECK(repair_structure(s, linear, exact()).changes.size() == r.changes.size());
  }
  // Random-unbuildable structures need one to four changes: the core-guided and the linear
  // search must agree on how many.
  GeneratorOptions g;
  g.size = 12;
  RepairOptions linear;
  linear.search = RepairSearch::linear;
  std::size_t most = 0;
  for (g.seed = 1; g.seed <= 8; ++g.seed) {
    const Structure unbuildable = generate(Family::random_unbuildable, g).structure;
    const RepairResult repaired = repair_structure(unbuildable, {}, exact());
    check_repaired(unbuildable, repaired);
    CHECK_FALSE(repaired.changes.empty());
    CHECK(repair_structure(unbuildable, linear, exact()).changes.size() == repaired.changes.size());
    most = std::max(most, repaired.changes.size());
  }
  CHECK(most >= 3);
  g.size = 8;
  g.seed = 1;

  // A buildable structure with one location raised by two bricks: lowering it back is a
  // candidate, so one change is always enough, and none is not (when it became unbuildable).
  for (const Family family : {Family::flat, Family::random_buildable}) {
    const Structure original = generate(family, g).structure;
    Random random(3);
    int broken = 0;
    for (int trial = 0; trial < 60 && broken < 3; ++trial) {
      Structure s = original;
      const Index v = static_cast<Index>(random.below(s.cell_count()));
      if (!s.is_location(v) || s.is_start(v) || s.is_exit(v)) continue;
      s.set_height(v, s.height(v) + 2);
      if (buildable(s)) continue;
      ++broken;
      INFO(to_string(family) << '\n' << format_structure(s));
      const RepairResult r = repair_structure(s, {}, exact());
      check_repaired(s, r);
      CHECK(r.changes.size() == 1);
    }
    CHECK(broken == 3);
  }
}

TEST_CASE("repair: the start beside a hole (cycle cuts) and several exits", "[repair]") {
  // The start lies on the face around the hole east of it, not on the outer face: cycles around
  // it have no directed face and are cut lazily. The tower of 3 has no way in.
  double cuts = 0;
  for (const char* text : {"1 1 1 1 1\n1 1S . 1 1\n1 1 1 1 1\n1 1 1 3 1\n1E 1 1 1 1E\n",
                           "1 1 1 1\n1 1S . 1\n1 1 1 3\n1 1 1 1E\n"}) {
    const Structure s = parse_structure(text, "inner-start");
    INFO(text);
    REQUIRE_FALSE(buildable(s));
    // With and without a first repair in hand before the search for the fewest: the solver's
    // calls differ, the answer does not.
    for (const std::uint64_t first : {std::uint64_t{0}, RepairOptions{}.repair_in_hand_conflicts}) {
      RepairOptions options;
      options.repair_in_hand_conflicts = first;
      const RepairResult r = repair_structure(s, options, exact());
      check_repaired(s, r);
      CHECK(r.changes.size() == 1);
      if (first == 0) cuts += r.statistics.extra_value("cycle_cuts");
    }
  }
  // The lazy cuts were exercised (one on the second without a first repair, CaDiCaL 1.5.3).
  CHECK(cuts >= 1);
}

TEST_CASE("repair: direction, keep, limits and bad input", "[repair]") {
  const Structure s = parse_structure("1S 1 1\n1 3 1\n1 1 1E\n", "fig-1e");
  RepairOptions lower;
  lower.direction = HeightChangeDirection::lower;
  const RepairResult lowered = repair_structure(s, lower, exact());
  check_repaired(s, lowered, lower);
  CHECK(lowered.changes.size() == 1);

  RepairOptions raise;
  raise.direction = HeightChangeDirection::raise;
  const RepairResult raised = repair_structure(s, raise, exact());
  check_repaired(s, raised, raise);
  CHECK(raised.changes.size() == 2);  // the centre cannot go down: two ramps up to it

  RepairOptions zero;
  zero.max_changes = 0;
  const RepairResult none = repair_structure(s, zero, exact());
  CHECK(none.status == RepairStatus::none_within_limit);
  CHECK(none.lower_bound == 1);

  // An exit between two neighbours receives from both: no height fixes Property 2.
  const Structure hopeless = parse_structure("1S 1E 1\n1 1 1\n", "hopeless");
  const RepairResult never = repair_structure(hopeless, {}, exact());
  CHECK(never.status == RepairStatus::none_within_limit);

  RepairOptions bad;
  bad.keep = {s.index(0, 0) + 100};
  CHECK_THROWS_AS(repair_structure(s, bad, exact()), std::invalid_argument);
  CHECK_THROWS_AS(repair_structure(Structure(2, 2), {}, exact()), std::invalid_argument);

  GeneratorOptions g;
  g.size = 60;
  g.holes = 0.1;
  const Structure large = generate(Family::terrain, g).structure;
  RepairOptions quick;
  quick.limits.time_limit_seconds = 0.05;
  const auto begin = std::chrono::steady_clock::now();
  const RepairResult limited = repair_structure(large, quick, exact());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  CHECK(seconds < 0.25);
  if (limited.status == RepairStatus::repaired) check_repaired(large, limited, quick);
}

TEST_CASE("repair: height_changes and describe", "[repair]") {
  const Structure a = parse_structure("1S 1 1\n1 3 1\n1 1 1E\n", "a");
  Structure b = a;
  b.set_height(a.index(1, 1), 2);
  const auto changes = height_changes(a, b);
  REQUIRE(changes.size() == 1);
  CHECK(describe(a, changes[0]) == "(1,1): 3 -> 2");
  CHECK_THROWS_AS(height_changes(a, Structure(2, 2)), std::invalid_argument);
}

TEST_CASE("repair --allow-add: a hole made a location bridges the corner of a moat", "[repair]") {
  // The keep's ring cannot be built (a sinkless ring: straight sides, corners without another
  // way out); no height change fixes that, a bridge to a corner does.
  const Structure moat = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/moat.txt");
  REQUIRE_FALSE(buildable(moat));
  RepairOptions heights_only;
  CHECK(repair_structure(moat, heights_only, exact()).status == RepairStatus::none_within_limit);
  RepairOptions add;
  add.allow_add = true;
  const RepairResult r = repair_structure(moat, add, exact());
  check_repaired(moat, r, add);
  REQUIRE(r.changes.size() == 1);
  CHECK(r.proved_fewest);
  CHECK(r.changes.front().from == 0);
  CHECK(r.changes.front().to == 1);
  // It lies in the moat beside a corner of the keep's ring.
  const Cell c = moat.cell(r.changes.front().location);
  const bool beside_a_corner =
      ((c.row == 1 || c.row == 5) && (c.col == 1 || c.col == 2 || c.col == 4 || c.col == 5)) ||
      ((c.col == 1 || c.col == 5) && (c.row == 2 || c.row == 4));
  CHECK(beside_a_corner);
  // Lowering only never adds a location.
  RepairOptions lower = add;
  lower.direction = HeightChangeDirection::lower;
  CHECK(repair_structure(moat, lower, exact()).status == RepairStatus::none_within_limit);
}

TEST_CASE("repair --allow-add --allow-remove: the fewest changes of any kind, as brute force",
          "[repair]") {
  Random random(31);
  int checked = 0, additions = 0, removals = 0;
  for (int trial = 0; trial < 900 && checked < 30; ++trial) {
    const Structure s = random_corner_structure(random, 3, 3 + (trial % 2), 4);
    if (!structure_problem(s).empty() || buildable(s)) continue;
    RepairOptions options;
    options.allow_add = true;
    options.allow_remove = trial % 3 != 0;
    options.max_changes = 2;
    options.max_step = 1;
    options.search = trial % 2 ? RepairSearch::linear : RepairSearch::core_guided;
    INFO(format_structure(s) << "allow_remove " << options.allow_remove);
    const RepairResult r = repair_structure(s, options, exact());
    REQUIRE(r.status != RepairStatus::undecided);
    if (r.status == RepairStatus::repaired) {
      check_repaired(s, r, options);
      CHECK(r.proved_fewest);
      for (const HeightChange& change : r.changes) {
        additions += change.from == 0;
        removals += change.to == 0;
      }
      if (!r.changes.empty()) CHECK_FALSE(some_repair_within(s, r.changes.size() - 1, options));
    } else {
      CHECK_FALSE(some_repair_within(s, 2, options));
    }
    ++checked;
  }
  CHECK(checked == 30);
  CHECK(additions > 0);
  CHECK(removals > 0);
}

TEST_CASE("repair at a limit: the repair in hand is returned, not proved the fewest", "[repair]") {
  // Terrain whose first model, before any search for the fewest, changes many heights although
  // the fewest changes are none. A node limit (the solver's conflicts) stops the search right
  // after it: the repair in hand comes back, valid, with the lower bound proved by then.
  GeneratorOptions g;
  g.size = 24, g.seed = 4, g.holes = 0.1;
  const Structure terrain = generate(Family::terrain, g).structure;
  const RepairResult full = repair_structure(terrain, {}, exact());
  check_repaired(terrain, full);
  CHECK(full.proved_fewest);
  int unproved = 0;
  for (const std::uint64_t limit : {1, 2, 4}) {
    RepairOptions stopped;
    stopped.limits.node_limit = limit;
    const RepairResult r = repair_structure(terrain, stopped, exact());
    INFO("node limit " << limit);
    REQUIRE(r.status == RepairStatus::repaired);
    check_repaired(terrain, r, stopped);
    if (r.proved_fewest) continue;
    ++unproved;
    CHECK(r.lower_bound < r.changes.size());
    CHECK(r.changes.size() > full.changes.size());
    CHECK_THAT(r.reason, Catch::Contains("not proved the fewest"));
  }
  CHECK(unproved > 0);
}

TEST_CASE("suggest_repair: one sentence with the command that makes it", "[repair]") {
  const Structure moat = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/moat.txt");
  const auto suggestion = suggest_repair(moat, exact(), 10);
  REQUIRE(suggestion);
  CHECK(suggestion->repair.changes.size() == 1);
  CHECK_THAT(suggestion->text, Catch::StartsWith("changing (") &&
                                   Catch::Contains("from a hole to height 1 makes it buildable") &&
                                   Catch::EndsWith("termes repair --allow-add"));
  // A structure that is buildable needs no suggestion.
  CHECK_FALSE(suggest_repair(parse_structure("1S 1\n1 1E\n", "flat"), exact(), 10));
  CHECK(describe_in_words(moat, {moat.index(2, 2), 1, 3}) == "(2,2) from height 1 to 3");
  CHECK(describe_in_words(moat, {moat.index(2, 2), 1, 0}) == "(2,2) from height 1 to a hole");
}
