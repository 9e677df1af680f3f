// A time limit for the part of a command that cannot stop by itself: reading, validating and
// preparing a large input (4 x 10^6 locations take about 4 s) run in library code that does not
// look at a clock. If that part is still running when the limit is reached, a watchdog thread
// says so and ends the process with exit 11 (undecided). Nothing has been written by then, so
// nothing is left half done. The part that follows (an optimisation, a simulation) honours the
// rest of the limit itself: disarm the deadline before it starts.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "front_end.hpp"

namespace termes::cli {

class InputDeadline {
 public:
  // No watchdog if `limit_seconds` is 0 (no limit). `what` names the work for the message.
  InputDeadline(std::chrono::steady_clock::time_point started, double limit_seconds,
                std::string what, bool quiet)
      : deadline_(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(limit_seconds))) {
    if (limit_seconds <= 0) return;
    watchdog_ = std::thread([this, limit_seconds, what = std::move(what), quiet] {
      std::unique_lock lock(mutex_);
      if (disarmed_.wait_until(lock, deadline_, [this] { return disarmed_flag_; })) return;
      if (!quiet)
        std::fputs(fmt::format("time limit of {} s reached while {}; nothing written\n",
                               limit_seconds, what)
                       .c_str(),
                   stderr);
      std::fflush(stderr);
      // No destructors: the main thread is mid-work.
      std::_Exit(front_end::exit_code(front_end::ExitStatus::undecided));
    });
  }
  ~InputDeadline() { disarm(); }
  InputDeadline(const InputDeadline&) = delete;
  InputDeadline& operator=(const InputDeadline&) = delete;

  void disarm() {
    if (!watchdog_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      disarmed_flag_ = true;
    }
    disarmed_.notify_one();
    watchdog_.join();
  }

 private:
  std::chrono::steady_clock::time_point deadline_;
  std::mutex mutex_;
  std::condition_variable disarmed_;
  bool disarmed_flag_ = false;
  std::thread watchdog_;
};

}  // namespace termes::cli
