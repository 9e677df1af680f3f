// One measured run of a scaling experiment: what was compiled, how it ended, how long it took and
// how much memory it used. One CSV row per run (csv.hpp), docs/guide.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace termes::scaling {

enum class RunStatus {
  map,          // the compiler returned a map, and the shared validator accepted it
  unbuildable,  // the compiler proved that no map exists
  undecided,    // the compiler gave up (a limit of its own, or an incomplete compiler got stuck)
  timeout,      // killed at the bench's time limit
  crash,        // the run ended in any other way: a signal, an exception, out of memory, an
                // invalid map; RunRecord::note says which
};
inline constexpr RunStatus all_run_statuses[] = {RunStatus::map, RunStatus::unbuildable,
                                                 RunStatus::undecided, RunStatus::timeout,
                                                 RunStatus::crash};
const char* to_string(RunStatus status);
std::optional<RunStatus> run_status_from_string(std::string_view name);
// map, unbuildable and undecided: the compiler finished within the limit.
bool finished(RunStatus status);

struct RunRecord {
  std::string compiler;
  std::string family;
  std::uint32_t size = 0;       // the grid is size x size cells
  std::uint64_t locations = 0;  // cells with a target height
  std::uint64_t bricks = 0;     // sum of the target heights
  std::uint32_t run = 0;        // 1..K within its size
  std::uint64_t seed = 0;       // of the generator and of the compiler
  RunStatus status = RunStatus::crash;
  // finished runs: the compiler alone (run_compiler's CompileStatistics::seconds, without
  // generation and validation); timeout and crash: wall time from the start of compilation until
  // the run was killed or ended (0 if it ended while generating the structure).
  double seconds = 0;
  std::uint64_t peak_rss_kb = 0;  // peak resident set of the run's process (wait4), KiB
  std::string note;               // why a run crashed; not part of the CSV row
};

}  // namespace termes::scaling
