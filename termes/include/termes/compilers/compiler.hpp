// The one compiler interface: a structure and options in; a status, a map, a reason and
// statistics out. The registry of all compilers by name is bfd/registry.hpp.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

enum class CompileStatus {
  map,          // a valid map was found (and checked by the validator)
  unbuildable,  // proved: no valid map exists (only complete compilers say this)
  undecided,    // a limit was reached, or an incomplete compiler found no map: proves nothing
};
const char* to_string(CompileStatus status);

// Progress of a long compilation, for a display on a terminal.
struct CompileProgress {
  std::string_view phase;   // e.g. "search", "disassembly"
  std::uint64_t done = 0;   // e.g. locations removed, nodes explored
  std::uint64_t total = 0;  // 0 if unknown
  double seconds = 0;
};

// What every compiler understands: limits, a seed, cancellation, progress, and its own
// declared options by name. Settings that only some compilers have (orderings, an objective,
// the SAT phases) are not fields here: each compiler declares them (Compiler::declared_options)
// and run_compiler checks them, so that no compiler silently ignores a setting.
struct CompileOptions {
  double time_limit_seconds = 0;  // 0: no limit
  // Resident memory of the whole process, in KiB, above which a compiler stops with
  // "undecided: memory limit" (0: no limit). Checked where the compiler looks at the clock.
  std::uint64_t memory_limit_kb = 0;
  std::uint64_t node_limit = 0;  // 0: no limit (search nodes of search-based compilers)
  std::uint64_t seed = 1;        // for randomised choices (the SAT solver's random walks)
  // The compiler's own options by declared name (`termes compile --set NAME=VALUE`), e.g.
  // {"phases", "none"} for sat; an option not given takes its declared default.
  std::map<std::string, std::string, std::less<>> parameters;
  const std::atomic<bool>* cancel = nullptr;  // set to true to stop as soon as possible
  // Called now and then (about every 0.2 s) by long compilations; may be empty.
  std::function<void(const CompileProgress&)> progress;
};

// One option a compiler declares: what the help shows and what run_compiler checks a value
// against. A value is accepted if it is one of `values` or, with no list, if `check` accepts it.
struct CompilerOption {
  std::string name;                 // as in `--set NAME=VALUE`, e.g. "variable-ordering"
  std::string description;          // one line for the help, without the values
  std::vector<std::string> values;  // the allowed values; empty: any value `check` accepts
  std::string default_value;        // taken when the option is not given
  // Without `values`: returns what is expected (e.g. "a non-negative number of seconds") if
  // the value is refused, nothing if accepted. Empty: every value is accepted here (the
  // compiler checks it itself, e.g. CaDiCaL's option names).
  std::function<std::optional<std::string>(std::string_view)> check;
  // What a value is called in messages ("unknown variable ordering 'x'"); empty: "value".
  std::string value_noun;
};

// The one-line help of an option: its description, its values and its default.
std::string option_help(const CompilerOption& option);
// A check for CompilerOption::check: a non-negative number of seconds.
std::optional<std::string> non_negative_seconds(std::string_view value);
// The same, or "auto".
std::optional<std::string> seconds_or_auto(std::string_view value);

struct CompileStatistics {
  std::uint64_t nodes = 0;     // search nodes / removal steps
  std::uint64_t failures = 0;  // dead ends (wipe-outs, backtracks, stuck frontiers)
  double seconds = 0;          // the compiler alone
  // Of `seconds`, the time spent after the verdict on explaining it (shrinking the reason of
  // "unbuildable" to a set of conflicting locations): seconds - explanation_seconds is the time
  // of the decision itself.
  double explanation_seconds = 0;
  double validation_seconds = 0;
  std::uint64_t peak_rss_kb = 0;  // of the whole process, at the end
  // Further counters particular to a compiler, e.g. {"connectivity_checks", 123}.
  std::vector<std::pair<std::string, double>> extra;
  // The first counter of that name in `extra`, or `missing`.
  double extra_value(std::string_view key, double missing = 0) const {
    for (const auto& [name, value] : extra)
      if (name == key) return value;
    return missing;
  }
};

struct CompileResult {
  CompileStatus status = CompileStatus::undecided;
  std::optional<Map> map;
  // unbuildable: why no map exists; undecided: which limit, or where and why the compiler got
  // stuck. Human-readable, may span several lines.
  std::string reason;
  // Locations a picture should highlight, e.g. those BFD could not remove.
  std::vector<Index> highlighted;
  CompileStatistics statistics;
};

class Compiler {
 public:
  virtual ~Compiler() = default;
  virtual std::string name() const = 0;         // as in docs/compilers.md, e.g. "bfd-planar"
  virtual std::string description() const = 0;  // one line, names the paper section
  // Complete compilers decide: a map or "unbuildable" unless a limit stops them.
  virtual bool is_complete() const = 0;
  // The structure is well formed (structure_problem is empty). Must not print or exit.
  virtual CompileResult compile(const Structure& structure,
                                const CompileOptions& options) const = 0;
  // The options of this compiler (CompileOptions::parameters), none by default.
  virtual const std::vector<CompilerOption>& declared_options() const;
};

// The declaration of `name` among the compiler's options, or nullptr.
const CompilerOption* find_option(const Compiler& compiler, std::string_view name);
// Throws std::invalid_argument, naming the compiler, the option and what is expected, unless
// every option in `options.parameters` is declared by the compiler with an allowed value.
void check_options(const Compiler& compiler, const CompileOptions& options);
// The value of a declared option: the one given, or the declared default.
std::string_view option_value(const CompileOptions& options, const CompilerOption& option);

// Runs a compiler the way every front end and test does: refuses a malformed structure and
// options the compiler does not declare or values it does not allow (check_options,
// std::invalid_argument), times the compiler, validates any map it returns with the shared
// validator (an invalid map is a bug: std::logic_error naming the first violation), and records
// the process's peak memory. A map in the result has passed the validator: callers need not
// validate it again.
CompileResult run_compiler(const Compiler& compiler, const Structure& structure,
                           const CompileOptions& options = {});

// Peak resident set size of this process so far, in KiB (getrusage).
std::uint64_t peak_rss_kb();
// Resident set size of this process now, in KiB (/proc/self/statm; 0 where unavailable).
std::uint64_t current_rss_kb();

// Time limit, node limit, memory limit and cancellation in one cheap check for compiler loops.
class StopCondition {
 public:
  explicit StopCondition(const CompileOptions& options);
  // True once a limit is hit; `nodes` is the caller's node count. Looks at the clock about once
  // a millisecond however long the caller's steps take: every call in a loop of slow steps
  // (bfd0's connectivity check over the whole grid), every 1024th in a fast search loop.
  bool should_stop(std::uint64_t nodes);
  // The same, looking at the clock and the cancellation flag on every call: for callers that
  // ask rarely (a SAT solver's terminator).
  bool should_stop_now(std::uint64_t nodes);
  // Why should_stop returned true, for CompileResult::reason.
  std::string reason() const;
  double elapsed_seconds() const;
  // With a time limit: the seconds left for work that checks the clock itself (a CSP search),
  // keeping back the time to release the memory in use (the limit covers that too).
  double remaining_seconds();
  // Calls options.progress if set and at least 0.2 s have passed since the last report.
  void report(std::string_view phase, std::uint64_t done, std::uint64_t total);

 private:
  const CompileOptions& options_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_report_;
  std::chrono::steady_clock::time_point last_look_;         // at the clock, by should_stop
  std::chrono::steady_clock::time_point last_memory_look_;  // at /proc, by should_stop_now
  std::uint32_t calls_ = 0;
  std::uint32_t stride_ = 1;           // calls of should_stop between looks at the clock
  std::uint64_t rss_kb_ = 0;           // resident memory at the last look at /proc
  std::uint64_t baseline_rss_kb_ = 0;  // when the condition was made (with a time limit)
  // Time to free the memory built since the condition was made (0.7 s per GiB): a compiler
  // stopped by the time limit stops this much earlier, so that the limit also covers releasing
  // its data.
  double release_seconds() const;
  enum class Why { none, time, nodes, memory, cancelled } why_ = Why::none;
};

}  // namespace termes
