#include "progress_display.hpp"

#include <fmt/format.h>

namespace termes::bench_cli {

ProgressDisplay::ProgressDisplay(bool enabled, std::size_t planned_runs)
    : line_(enabled),
      planned_runs_(planned_runs),
      bench_started_(std::chrono::steady_clock::now()) {}

void ProgressDisplay::start_run(std::size_t run_number, const scaling::RunRequest& request,
                                std::uint32_t runs_per_size) {
  if (!line_.enabled()) return;
  // At most this many; a timeout or crash skips the rest of its series.
  current_ = fmt::format("[{}/{}] {} {} size {} ({} cells) run {}/{}", run_number, planned_runs_,
                         request.compiler->name(), to_string(request.family), request.size,
                         std::uint64_t{request.size} * request.size, request.run, runs_per_size);
  update(scaling::RunPhase::generating, 0);
}

void ProgressDisplay::update(scaling::RunPhase phase, double seconds) {
  if (!line_.enabled()) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_started_).count();
  const char* doing = phase == scaling::RunPhase::generating ? "generating" : "compiling";
  line_.show("{}: {} {:.1f} s  (bench {:.0f} s)", current_, doing, seconds, elapsed);
}

void ProgressDisplay::clear() { line_.clear(); }

}  // namespace termes::bench_cli
