#include "termes/compilers/compiler.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include "termes/model/validator.hpp"

namespace termes {

const char* to_string(CompileStatus status) {
  switch (status) {
    case CompileStatus::map:
      return "map";
    case CompileStatus::unbuildable:
      return "unbuildable";
    case CompileStatus::undecided:
      return "undecided";
  }
  return "?";
}

std::uint64_t peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss);  // Linux reports KiB
}

std::uint64_t current_rss_kb() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (statm == nullptr) return 0;
  unsigned long long size_pages = 0, resident_pages = 0;
  const int read = std::fscanf(statm, "%llu %llu", &size_pages, &resident_pages);
  std::fclose(statm);
  if (read != 2) return 0;
  return resident_pages * static_cast<unsigned long long>(sysconf(_SC_PAGESIZE)) / 1024;
}

namespace {

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

const std::vector<CompilerOption>& Compiler::declared_options() const {
  static const std::vector<CompilerOption> none;
  return none;
}

std::string option_help(const CompilerOption& option) {
  std::string values = listed(option.values);
  if (!option.default_value.empty())
    values += (values.empty() ? "default: " : "; default: ") + option.default_value;
  return values.empty() ? option.description : option.description + " (" + values + ")";
}

std::optional<std::string> non_negative_seconds(std::string_view value) {
  const std::string text(value);
  try {
    std::size_t used = 0;
    const double seconds = std::stod(text, &used);
    if (used == text.size() && seconds >= 0 && seconds < 1e15) return std::nullopt;
  } catch (const std::exception&) {
  }
  return "a non-negative number of seconds";
}

std::optional<std::string> seconds_or_auto(std::string_view value) {
  if (value == "auto" || !non_negative_seconds(value)) return std::nullopt;
  return "a non-negative number of seconds, or auto";
}

const CompilerOption* find_option(const Compiler& compiler, std::string_view name) {
  for (const CompilerOption& option : compiler.declared_options())
    if (option.name == name) return &option;
  return nullptr;
}

void check_options(const Compiler& compiler, const CompileOptions& options) {
  for (const auto& [name, value] : options.parameters) {
    const CompilerOption* option = find_option(compiler, name);
    if (option == nullptr) {
      std::vector<std::string> names;
      for (const CompilerOption& known : compiler.declared_options()) names.push_back(known.name);
      throw std::invalid_argument(
          fmt::format("the compiler {} has no parameter '{}' ({})", compiler.name(), name,
                      names.empty() ? "it takes none" : "it knows " + listed(names)));
    }
    const std::string shown = value.size() > 40 ? value.substr(0, 40) + "..." : value;
    if (!option->values.empty() &&
        std::find(option->values.begin(), option->values.end(), value) == option->values.end())
      throw std::invalid_argument(
          option->value_noun.empty()
              ? fmt::format("{}: unknown value '{}' for {} (expected {})", compiler.name(), shown,
                            name, listed(option->values))
              : fmt::format("{}: unknown {} '{}' (expected {})", compiler.name(),
                            option->value_noun, shown, listed(option->values)));
    if (option->values.empty() && option->check)
      if (const std::optional<std::string> expected = option->check(value))
        throw std::invalid_argument(
            fmt::format("{}: {}: expected {}, got '{}'", compiler.name(), name, *expected, shown));
  }
}

std::string_view option_value(const CompileOptions& options, const CompilerOption& option) {
  const auto given = options.parameters.find(option.name);
  return given == options.parameters.end() ? std::string_view{option.default_value}
                                           : std::string_view{given->second};
}

CompileResult run_compiler(const Compiler& compiler, const Structure& structure,
                           const CompileOptions& options) {
  // Options first, so that a wrong one is reported even for a structure refused below.
  check_options(compiler, options);
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw std::invalid_argument(problem);
  using Clock = std::chrono::steady_clock;
  const auto begin = Clock::now();
  CompileResult result = compiler.compile(structure, options);
  const auto compiled = Clock::now();
  result.statistics.seconds = std::chrono::duration<double>(compiled - begin).count();
  if (result.status == CompileStatus::map) {
    if (!result.map) throw std::logic_error(compiler.name() + " reported a map but returned none");
    const ValidationReport report = validate_map(structure, *result.map);
    if (!report.valid())
      throw std::logic_error(fmt::format("{} returned an invalid map: {}; {}", compiler.name(),
                                         report.summary(), report.lines(1).front()));
    result.statistics.validation_seconds =
        std::chrono::duration<double>(Clock::now() - compiled).count();
  } else if (result.status == CompileStatus::unbuildable && !compiler.is_complete()) {
    throw std::logic_error(compiler.name() + " is incomplete but claimed a structure unbuildable");
  }
  result.statistics.peak_rss_kb = peak_rss_kb();
  return result;
}

StopCondition::StopCondition(const CompileOptions& options)
    : options_(options),
      start_(std::chrono::steady_clock::now()),
      last_report_(start_),
      last_look_(start_),
      last_memory_look_(start_),
      // Only what is built under this condition is freed at its end: the process's memory
      // before (the structure, a sanitizer's shadow memory) is not counted.
      baseline_rss_kb_(options.time_limit_seconds > 0 ? current_rss_kb() : 0) {
  rss_kb_ = baseline_rss_kb_;
}

bool StopCondition::should_stop(std::uint64_t nodes) {
  if (why_ != Why::none) return true;
  if (options_.node_limit != 0 && nodes >= options_.node_limit) {
    why_ = Why::nodes;
    return true;
  }
  if (++calls_ < stride_) return false;
  calls_ = 0;
  // Adapt the stride so that the clock is read about once a millisecond: a fixed stride is
  // either too costly for a fast loop or, for a loop of slow steps, overruns the limit by
  // seconds (1024 of bfd0's linear-time steps on 10^6 locations).
  const auto now = std::chrono::steady_clock::now();
  const auto since = now - last_look_;
  last_look_ = now;
  using std::chrono::microseconds;
  if (since > microseconds(2000) && stride_ > 1)
    stride_ /= 2;
  else if (since < microseconds(500) && stride_ < 1024)
    stride_ *= 2;
  return should_stop_now(nodes);
}

bool StopCondition::should_stop_now(std::uint64_t nodes) {
  if (why_ != Why::none) return true;
  if (options_.node_limit != 0 && nodes >= options_.node_limit) {
    why_ = Why::nodes;
    return true;
  }
  if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) {
    why_ = Why::cancelled;
    return true;
  }
  if (options_.time_limit_seconds == 0 && options_.memory_limit_kb == 0) return false;
  // Reading /proc costs a system call: at most every 10 ms.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_memory_look_ >= std::chrono::milliseconds(10)) {
    last_memory_look_ = now;
    rss_kb_ = current_rss_kb();
    if (options_.memory_limit_kb != 0 && rss_kb_ >= options_.memory_limit_kb) {
      why_ = Why::memory;
      return true;
    }
  }
  if (options_.time_limit_seconds > 0 &&
      std::chrono::duration<double>(now - start_).count() + release_seconds() >=
          options_.time_limit_seconds) {
    why_ = Why::time;
    return true;
  }
  return false;
}

std::string StopCondition::reason() const {
  switch (why_) {
    case Why::time:
      return fmt::format("time limit of {} s reached", options_.time_limit_seconds);
    case Why::nodes:
      return fmt::format("node limit of {} reached", options_.node_limit);
    case Why::memory:
      return fmt::format("memory limit of {} MB reached", options_.memory_limit_kb / 1024);
    case Why::cancelled:
      return "cancelled";
    case Why::none:
      break;
  }
  return "no limit reached";
}

double StopCondition::release_seconds() const {
  // Freeing 10^6 locations' worth of solver (about a gigabyte of small blocks) takes 0.3-0.5 s,
  // and up to 0.7 s on a busy machine.
  const std::uint64_t built_kb = rss_kb_ > baseline_rss_kb_ ? rss_kb_ - baseline_rss_kb_ : 0;
  return 0.7 * static_cast<double>(built_kb) / (1024.0 * 1024.0);
}

double StopCondition::remaining_seconds() {
  rss_kb_ = current_rss_kb();
  return std::max(0.0, options_.time_limit_seconds - elapsed_seconds() - release_seconds());
}

double StopCondition::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void StopCondition::report(std::string_view phase, std::uint64_t done, std::uint64_t total) {
  if (!options_.progress) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_report_ < std::chrono::milliseconds(200)) return;
  last_report_ = now;
  options_.progress({phase, done, total, elapsed_seconds()});
}

}  // namespace termes
