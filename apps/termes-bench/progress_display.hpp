// What termes-bench shows on its progress line (front_end::ProgressLine): which run of how
// many, compiler, family, size, run number, what the run is doing and for how long, and the
// bench's elapsed time.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "progress_line.hpp"
#include "scaling/isolated_run.hpp"

namespace termes::bench_cli {

class ProgressDisplay {
 public:
  // enabled: false draws nothing (not a terminal, or --quiet).
  ProgressDisplay(bool enabled, std::size_t planned_runs);

  // Describes the run that starts now (run_number-th of the planned runs).
  void start_run(std::size_t run_number, const scaling::RunRequest& request,
                 std::uint32_t runs_per_size);
  // Redraws the line; a scaling::RunWatcher calls this while the run goes on.
  void update(scaling::RunPhase phase, double seconds);
  // Removes the line, so that a message can be printed on a clean line.
  void clear();

 private:
  front_end::ProgressLine line_;
  std::size_t planned_runs_;
  std::string current_;
  std::chrono::steady_clock::time_point bench_started_;
};

}  // namespace termes::bench_cli
