// Breadth-first disassembly (Sec. 6, Alg. 1): hand-worked walkthroughs with exact removal
// orders, the stuck reports, exits, the connectivity precondition and the limits. Each case runs
// all three connectivity tests through the one loop.
#include <atomic>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "bfd_variants.hpp"
#include "support/structure_text.hpp"

using namespace termes;
using namespace termes::bfd;
using namespace termes::bfd::testing;
using termes::testing::parse;

namespace {

std::vector<Index> cells(const Structure& s, std::initializer_list<Cell> list) {
  std::vector<Index> out;
  for (const Cell c : list) out.push_back(s.index(c));
  return out;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

// Fig. 3 setting: 3 x 3, start (0,0), exit (2,2). Cells by index:
//   0 1 2
//   3 4 5
//   6 7 8
TEST_CASE("walkthrough: flat 3 x 3 is disassembled breadth-first from the exit", "[bfd][alg1]") {
  const Structure s = parse("1S 1 1\n1 1 1\n1 1 1E\n");
  // Frontier [8]. 8 (the exit) goes; push 5, 7 -> [5 7]. 5 (has 8 south; west 4 and north 2
  // unremoved but not opposite) goes; push 2, 4 -> [7 2 4]. 7 goes; push 6 (4 queued) ->
  // [2 4 6]. 2 goes; push 1 -> [4 6 1]. 4 (east 5, south 7 removed) goes; push 3 -> [6 1 3].
  // 6 goes -> [1 3]. 1 goes; push 0 -> [3 0]. 3 goes -> [0]. The start goes last.
  const std::vector<Index> expected{8, 5, 7, 2, 4, 6, 1, 3, 0};
  for (const RetryPolicy retry : {RetryPolicy::on_rediscovery, RetryPolicy::after_every_removal}) {
    const Run run = disassemble_with_every_test(s, retry);
    CHECK(run.end == DisassemblyEnd::complete);
    CHECK(run.order == expected);
    CHECK(run.outcome.blocked_attempts == 0);
  }
  const CompileResult result = compile_with_every_bfd(s);
  REQUIRE(result.status == CompileStatus::map);
  CHECK(*result.map == map_from_removal_order(s, expected));
  // Edges point from later- to earlier-removed: east and south everywhere.
  CHECK(result.map->points(0, 1));
  CHECK(result.map->points(3, 4));
  CHECK(result.map->points(1, 4));
  CHECK(result.map->points(5, 8));
}

TEST_CASE("walkthrough: 3 x 3 with heights, two candidates fail and come back", "[bfd][alg1]") {
  // 1S 1 1      7-8 is too steep (1 vs 3): 8 discovers only 5.
  // 1  1 2
  // 1  1 3E
  const Structure s = parse("1S 1 1\n1 1 2\n1 1 3E\n");
  // [8]: 8 goes; push 5 (7 is steep) -> [5]. 5 goes; push 2, 4 -> [2 4]. 2 goes; push 1 ->
  // [4 1]. 4 fails: north 1 and south 7 unremoved (Property 2) and leaves -> [1]. 1 goes; its
  // south 4 is discovered again, then 0 -> [4 0]. 4 goes (north removed now); push 7, 3 ->
  // [0 7 3]. 0 fails: the start goes last -> [7 3]. 7 goes; push 6 -> [3 6]. 3 fails: north 0
  // and south 6 unremoved -> [6]. 6 goes; 3 is discovered again -> [3]. 3 goes; 0 is discovered
  // again -> [0]. 0 goes.
  const Run run = disassemble_with_every_test(s);
  CHECK(run.end == DisassemblyEnd::complete);
  CHECK(run.order == std::vector<Index>{8, 5, 2, 1, 4, 7, 6, 3, 0});
  CHECK(run.outcome.attempts == 12);
  CHECK(run.outcome.blocked_attempts == 3);
  // Putting failed candidates back at the end gives the same order here; the start, parked
  // after 4 goes, is tried once more (after 7) than under Alg. 1.
  const Run patient = disassemble_with_every_test(s, RetryPolicy::after_every_removal);
  CHECK(patient.order == run.order);
  CHECK(patient.outcome.blocked_attempts == 4);
  const CompileResult result = compile_with_every_bfd(s);
  REQUIRE(result.status == CompileStatus::map);
  CHECK(result.statistics.failures == 3);
  CHECK(result.map->points(7, 8));  // steep, but directed like every edge: 7 removed after 8
}

TEST_CASE("walkthrough: 3 x 3 where Alg. 1 does not retry, but putting back would", "[bfd][alg1]") {
  // 1S 1 1      4 (height 3) is steep to 1 and 3; 4-5 and 4-7 are traversable.
  // 1  3 2
  // 1  2 1E
  const Structure s = parse("1S 1 1\n1 3 2\n1 2 1E\n");
  // [8]: 8 goes; push 5, 7 -> [5 7]. 5 goes; push 2, 4 -> [7 2 4]. 7 fails: 4 would hang on 7
  // alone (would disconnect) -> [2 4]. 2 goes; push 1 -> [4 1]. 4 fails: north 1 and south 7
  // unremoved -> [1]. 1 goes; 4 is steep to 1, so only 0 is discovered -> [0]. 0 fails (the
  // start goes last) -> []: stuck with 0, 3, 4, 6, 7 left, although 4 is removable now.
  const Run run = disassemble_with_every_test(s);
  CHECK(run.end == DisassemblyEnd::stuck);
  CHECK(run.order == std::vector<Index>{8, 5, 2, 1});
  REQUIRE(run.outcome.blocked_frontier.size() == 3);
  CHECK(run.outcome.blocked_frontier[0].location == 0);
  CHECK(run.outcome.blocked_frontier[0].when_tried == bit(Blocker::start_goes_last));
  CHECK(run.outcome.blocked_frontier[1].location == 4);
  CHECK(run.outcome.blocked_frontier[1].when_tried == bit(Blocker::between_two_unvisited));
  CHECK(run.outcome.blocked_frontier[2].location == 7);
  CHECK(run.outcome.blocked_frontier[2].when_tried == bit(Blocker::would_disconnect));

  const CompileResult result = compile_with_every_bfd(s);
  CHECK(result.status == CompileStatus::undecided);
  CHECK(result.highlighted == std::vector<Index>{0, 3, 4, 6, 7});
  CHECK(contains(result.reason, "stuck after removing 4 of 9 locations"));
  CHECK(contains(result.reason, "(0,0): the start goes last (4 other locations left)"));
  CHECK(contains(result.reason,
                 "(1,1): removable now, but not tried again (when last tried: "
                 "between two unvisited neighbours)"));
  CHECK(contains(result.reason, "(2,1): would disconnect the unvisited part"));
  CHECK(contains(result.reason, "BFD is incomplete"));

  // Putting 7 and 4 back: after 1 goes the frontier is [7 4 0]; 7 fails again, 4 goes, and the
  // rest follows: 7, 6, 3, 0.
  const Run patient = disassemble_with_every_test(s, RetryPolicy::after_every_removal);
  CHECK(patient.end == DisassemblyEnd::complete);
  CHECK(patient.order == std::vector<Index>{8, 5, 2, 1, 4, 7, 6, 3, 0});
}

TEST_CASE("walkthrough: a dead end gets BFD stuck whatever the retry policy", "[bfd][alg1]") {
  // 1S 2 1      4 (height 3) is traversable only to 1: a dead end, so no map exists.
  // 1  3 1
  // 1  1 1E
  const Structure s = parse("1S 2 1\n1 3 1\n1 1 1E\n");
  // [8]: 8, 5, 7, 2, 6 go; 1 fails (4 would be cut off); 3 goes; 0 fails (the start goes last).
  for (const RetryPolicy retry : {RetryPolicy::on_rediscovery, RetryPolicy::after_every_removal}) {
    const Run run = disassemble_with_every_test(s, retry);
    CHECK(run.end == DisassemblyEnd::stuck);
    CHECK(run.order == std::vector<Index>{8, 5, 7, 2, 6, 3});
  }
  const CompileResult result = compile_with_every_bfd(s);
  CHECK(result.status == CompileStatus::undecided);  // never "unbuildable": BFD is incomplete
  CHECK(result.highlighted == std::vector<Index>{0, 1, 4});
  CHECK(contains(result.reason, "(0,1): would disconnect the unvisited part"));
}

TEST_CASE("fact 1: the smallest known buildable structure on which Alg. 1 gets stuck",
          "[bfd][stuck]") {
  const Structure s = parse(
      "1S 1 1 1 1\n"
      "2  1 1 1 1\n"
      "3  3 1 2 1\n"
      "3  3 3 3 1E\n");
  const CompileResult result = compile_with_every_bfd(s);
  REQUIRE(result.status == CompileStatus::undecided);
  CHECK(result.highlighted == cells(s, {{0, 0}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}}));
  CHECK(contains(result.reason, "stuck after removing 13 of 20 locations: 7 locations left"));
  CHECK(contains(result.reason, "(0,0): the start goes last"));
  CHECK(contains(result.reason,
                 "(1,1): between two unvisited neighbours (west (1,0), east (1,2)); would "
                 "disconnect the unvisited part"));
  CHECK(contains(result.reason, "(2,2): removable now, but not tried again"));
  CHECK(contains(result.reason, "BFD is incomplete: getting stuck proves nothing"));
  // It is buildable: retrying failed candidates after every removal finds a valid map.
  const Run patient = disassemble_with_every_test(s, RetryPolicy::after_every_removal);
  REQUIRE(patient.end == DisassemblyEnd::complete);
  CHECK(validate_map(s, map_from_removal_order(s, patient.order)).valid());
}

TEST_CASE("docs/examples/developers.txt: buildable, and Alg. 1 gets stuck", "[bfd][stuck]") {
  const Structure s = read_structure_file(TERMES_SOURCE_DIR "/docs/examples/developers.txt");
  const CompileResult result = compile_with_every_bfd(s);
  REQUIRE(result.status == CompileStatus::undecided);
  CHECK(result.highlighted == cells(s, {{0, 1}, {0, 2}, {1, 2}}));
  CHECK(contains(result.reason, "(0,1): the start goes last (2 other locations left)"));
  CHECK(contains(result.reason, "(0,2): would disconnect the unvisited part"));
  CHECK(contains(result.reason,
                 "(1,2): removable now, but not tried again (when last tried: "
                 "between two unvisited neighbours)"));
  const Run patient = disassemble_with_every_test(s, RetryPolicy::after_every_removal);
  REQUIRE(patient.end == DisassemblyEnd::complete);
  CHECK(validate_map(s, map_from_removal_order(s, patient.order)).valid());
}

TEST_CASE("multiple exits: the frontier starts with all of them", "[bfd][exits]") {
  // 0 1 2E
  // 3 4 5
  // 6 7 8E
  const Structure s = parse("1S 1 1E\n1 1 1\n1 1 1E\n");
  // [2 8]: 2 goes; push 5, 1 -> [8 5 1]. 8 goes (no neighbour removed yet); push 7 ->
  // [5 1 7]. 5, 1, 7, 4 go; 0 fails (start); 6, 3, 0 go.
  const Run run = disassemble_with_every_test(s);
  CHECK(run.end == DisassemblyEnd::complete);
  CHECK(run.order == std::vector<Index>{2, 8, 5, 1, 7, 4, 6, 3, 0});
  const CompileResult result = compile_with_every_bfd(s);
  REQUIRE(result.status == CompileStatus::map);
  CHECK(result.map->points(5, 2));
  CHECK(result.map->points(5, 8));  // 5 feeds both exits
}

TEST_CASE("an exit between two locations cannot be removed (Property 2)", "[bfd][exits]") {
  const Structure s = parse("1S 1E 1\n");
  const CompileResult result = compile_with_every_bfd(s);
  CHECK(result.status == CompileStatus::undecided);
  CHECK(result.statistics.nodes == 0);
  CHECK(result.highlighted == std::vector<Index>{0, 1, 2});
  CHECK(
      contains(result.reason, "(0,1): between two unvisited neighbours (west (0,0), east (0,2))"));
}

TEST_CASE("an exit next to a removed exit cannot be removed (it would get an outgoing edge)",
          "[bfd][exits]") {
  const Structure s = parse("1S 1 1E\n1 1 1E\n");
  const CompileResult result = compile_with_every_bfd(s);
  CHECK(result.status == CompileStatus::undecided);
  CHECK(contains(result.reason,
                 "(1,2): an exit must be removed before its neighbours (already "
                 "removed: north (0,2))"));
  CHECK(
      contains(result.reason, "(1,1): between two unvisited neighbours (west (1,0), east (1,2))"));
}

TEST_CASE("a disconnected traversable graph stops disassembly before it starts", "[bfd]") {
  const Structure s = parse("1S 3 1E\n1 3 1\n");
  const Run run = disassemble_with_every_test(s);
  CHECK(run.end == DisassemblyEnd::disconnected);
  CHECK(run.order.empty());
  CHECK(run.outcome.unreachable == cells(s, {{0, 1}, {0, 2}, {1, 1}, {1, 2}}));
  const CompileResult result = compile_with_every_bfd(s);
  CHECK(result.status == CompileStatus::undecided);
  CHECK(result.highlighted == run.outcome.unreachable);
  CHECK(contains(result.reason, "the traversable graph is not connected; 4 of 6 locations"));
}

TEST_CASE("two locations: the exit, then the start", "[bfd]") {
  const Structure s = parse("1S 2E\n");
  CHECK(disassemble_with_every_test(s).order == std::vector<Index>{1, 0});
  CHECK(compile_with_every_bfd(s).status == CompileStatus::map);
}

TEST_CASE("map_from_removal_order points every edge from later to earlier", "[bfd]") {
  const Structure s = parse("1S 1\n. 1E\n");
  const Map map = map_from_removal_order(s, std::vector<Index>{3, 1, 0});
  CHECK(map.points(0, 1));
  CHECK(map.points(1, 3));
  CHECK(validate_map(s, map).valid());
  CHECK_THROWS_AS(map_from_removal_order(s, std::vector<Index>{3, 0}), std::invalid_argument);
}

TEST_CASE("DisassemblyState::restore_last undoes removals", "[bfd]") {
  const Structure s = parse("1S 1 1E\n");
  DisassemblyState state(s);
  state.remove(2);
  state.remove(1);
  CHECK(state.remaining() == 1);
  state.restore_last();
  CHECK(state.remaining() == 2);
  CHECK(state.is_unremoved_location(1));
  CHECK(state.removal_order() == std::vector<Index>{2});
  CHECK(state.is_removed(2));
}

namespace {
Structure flat_square(std::uint32_t n) {
  Structure s(n, n);
  for (Index i = 0; i < s.cell_count(); ++i) s.set_height(i, 1);
  s.set_start(0);
  s.add_exit(s.index(n - 1, n - 1));
  return s;
}
}  // namespace

TEST_CASE("limits give undecided with the limit as the reason", "[bfd][limits]") {
  const Structure s = flat_square(60);
  for (const char* name : {"bfd-planar", "bfd", "bfd0"}) {
    const Compiler& compiler = *builtin_compilers().find(name);
    CompileOptions nodes;
    nodes.node_limit = 5;
    const CompileResult by_nodes = run_compiler(compiler, s, nodes);
    CHECK(by_nodes.status == CompileStatus::undecided);
    CHECK(by_nodes.statistics.nodes == 5);
    CHECK(contains(by_nodes.reason, "node limit of 5 reached after removing 5 of 3600"));
    CHECK(by_nodes.highlighted.size() == 3595);

    std::atomic<bool> cancel{true};
    CompileOptions cancelled;
    cancelled.cancel = &cancel;
    const CompileResult by_cancel = run_compiler(compiler, s, cancelled);
    CHECK(by_cancel.status == CompileStatus::undecided);
    CHECK(contains(by_cancel.reason, "cancelled"));
  }
}

TEST_CASE("bfd0 respects the time limit and reports progress", "[bfd][limits]") {
  // Quadratic for bfd0: about 15 s in Release, so the limit is reached on any machine. Progress
  // is reported at most every 0.2 s, and a limit of 1 s leaves room for a busy machine.
  const Structure s = flat_square(200);
  std::vector<CompileProgress> reports;
  CompileOptions options;
  options.time_limit_seconds = 1.0;
  options.progress = [&reports](const CompileProgress& p) { reports.push_back(p); };
  const CompileResult result = run_compiler(*builtin_compilers().find("bfd0"), s, options);
  CHECK(result.status == CompileStatus::undecided);
  CHECK(contains(result.reason, "time limit of 1 s reached"));
  REQUIRE_FALSE(reports.empty());
  CHECK(reports.front().phase == "disassembly");
  CHECK(reports.front().total == 40000);
  CHECK(reports.back().done < 40000);
}

TEST_CASE("GridNeighbours agrees with Structure::neighbour and exact division", "[bfd]") {
  for (const auto& [rows, cols] : {std::pair{1u, 2u}, std::pair{5u, 1u}, std::pair{1u, 7u},
                                   std::pair{7u, 13u}, std::pair{64u, 3u}, std::pair{3u, 1024u}}) {
    Structure s(rows, cols);
    for (Index i = 0; i < s.cell_count(); ++i)
      if ((i * 7) % 5 != 0) s.set_height(i, 1);  // some holes
    const GridNeighbours grid(s);
    for (Index i = 0; i < s.cell_count(); ++i) {
      CHECK(grid.row(i) == i / cols);
      const std::array<Index, 4> n = grid(i);
      for (const Direction d : all_directions)
        CHECK(n[static_cast<unsigned>(d)] == s.neighbour(i, d));
    }
  }
  // The multiply-shift division for widths and indices far beyond the test grids.
  for (const std::uint32_t cols : {2u, 3u, 7u, 1000u, 4096u, 65535u, 65536u}) {
    const Structure s(1, cols);  // (only the width matters for row())
    const GridNeighbours grid(s);
    for (const std::uint32_t v : {0u, 1u, cols - 1, cols, 123'456'789u, 4'294'967'294u})
      CHECK(grid.row(v) == v / cols);
  }
}
