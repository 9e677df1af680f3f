// The one progress display of the command-line programs: a single line on standard error,
// redrawn in place, shown only on a terminal (logs, pipes and cluster jobs stay clean).
// Header-only, for the programs in apps/.
#pragma once

#include <cstdio>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

namespace termes::front_end {

// True if standard error is a terminal.
inline bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

class ProgressLine {
 public:
  // enabled: false draws nothing (not a terminal, or --quiet).
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  // Enabled on a terminal unless `quiet`.
  static ProgressLine on_terminal(bool quiet) {
    return ProgressLine(!quiet && stderr_is_terminal());
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ProgressLine(ProgressLine&&) = default;
  // A message printed after an error must not land on the end of a progress line.
  ~ProgressLine() { clear(); }

  bool enabled() const { return enabled_; }

  // Replaces the line with the formatted text (the rest of the old line is erased).
  template <typename... Args>
  void show(fmt::format_string<Args...> format, Args&&... args) {
    if (!enabled_) return;
    fmt::print(stderr, "\r{}\033[K", fmt::format(format, std::forward<Args>(args)...));
    std::fflush(stderr);
    shown_ = true;
  }

  // Removes the line, so that the next message starts on a clean line.
  void clear() {
    if (!shown_) return;
    fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace termes::front_end
