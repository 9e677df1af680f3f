// One run of a compiler in child processes of its own (fork), so that a crash, a runaway
// allocation or a run past the time limit cannot take down the bench. One child generates the
// structure and hands it, in the text format, to a second child forked from the bench, which
// compiles it with run_compiler (which validates any map) on a heap the generator never touched
// and reports through a pipe. The parent kills the compiling child with SIGKILL at the time limit
// and reads its peak resident set with wait4.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "scaling/run_record.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/generators/generators.hpp"

namespace termes::scaling {

struct RunRequest {
  const Compiler* compiler = nullptr;
  Family family = Family::flat;
  std::uint32_t size = 0;
  std::uint32_t run = 1;
  std::uint64_t seed = 1;
  Height max_height = 7;
  // Counted from the moment the compiling child has the structure: the warm-up, compilation
  // and validation. 0: none.
  double time_limit_seconds = 0;
  std::uint64_t memory_limit_mb = 0;  // RLIMIT_AS of each child; 0: none
  // Compile the family's smallest structure once before the measured compilation (inside the
  // time limit, outside `seconds`), so that a fresh process's one-time costs are not measured.
  bool warm_up = true;
  double holes = 0.05;                                         // terrain only
  std::uint32_t exits = 1;                                     // GeneratorOptions::exits
  StartPlacement start = StartPlacement::corner;               // GeneratorOptions::start
  std::optional<std::uint32_t> bridges;                        // castle only
  std::map<std::string, std::string, std::less<>> parameters;  // CompileOptions::parameters
  // The option "explain-seconds" of the compilers that declare it: 0 by default, so that a run
  // measures the decision.
  double explanation_seconds = 0;
};

// Where a run is, for a progress display.
enum class RunPhase { generating, compiling };
// Called about every 0.1 s while the parent waits: the phase, and the seconds spent in it.
using RunWatcher = std::function<void(RunPhase phase, double seconds)>;

// Runs one request and says how it ended; never throws for anything the child does.
// Throws std::system_error if the child cannot be created.
RunRecord run_isolated(const RunRequest& request, const RunWatcher& watcher = {});

}  // namespace termes::scaling
