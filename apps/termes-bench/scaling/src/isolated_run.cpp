#include "scaling/isolated_run.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

namespace termes::scaling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// The child reports to the parent through a pipe, one line per message:
//   "generated LOCATIONS BRICKS"  the structure exists; compilation starts now
//   "result STATUS SECONDS"       run_compiler returned (and the validator accepted any map)
//   "error MESSAGE"               an exception ended the run; MESSAGE is made one line
void write_message(int fd, const std::string& message) {
  const std::string line = message + '\n';
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = write(fd, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone; nothing to report to
    written += static_cast<std::size_t>(n);
  }
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// The peak memory of a run is that of compiling and validating (with the structure in memory),
// not of generating: the unbuildable families' certificates take several times a compiler's
// memory. So the generator's freed memory goes back to the system and the high-water mark
// restarts from the current resident set (Linux >= 4.0, proc(5) "clear_refs" value 5). Where that
// file cannot be written, the peak of the whole run is reported instead.
void restart_peak_rss() {
  malloc_trim(0);
  const int fd = open("/proc/self/clear_refs", O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  [[maybe_unused]] const ssize_t written = write(fd, "5", 1);
  close(fd);
}

// Runs in the forked child and never returns. Only _exit: the parent's buffered output and
// static objects belong to the parent.
[[noreturn]] void run_child(const RunRequest& request, int report_fd, pid_t parent) {
  // If the bench itself is killed (Ctrl-C, a cluster's time limit), the run goes with it.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  // Compilers must not print; should one do so anyway, keep it out of the CSV on stdout.
  dup2(STDERR_FILENO, STDOUT_FILENO);
  if (request.memory_limit_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(request.memory_limit_mb) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
  int exit_code = 0;
  try {
    GeneratorOptions generator;
    generator.size = request.size;
    generator.seed = request.seed;
    generator.max_height = request.max_height;
    generator.holes = request.holes;
    generator.exits = request.exits;
    Structure structure = generate(request.family, generator).structure;
    write_message(report_fd, fmt::format("generated {} {}", structure.location_count(),
                                         structure.brick_count()));
    CompileOptions options;
    options.seed = request.seed;
    options.parameters = request.parameters;
    // The bench-wide explanation budget, for the compilers that explain (sat, exact); an
    // explicit --set explain-seconds=... wins.
    if (find_option(*request.compiler, "explain-seconds"))
      options.parameters.emplace("explain-seconds", fmt::format("{}", request.explanation_seconds));
    if (request.warm_up) {
      // A fresh process pays once for lazy symbol binding, the allocator's first pages and
      // copy-on-write faults: a few hundred microseconds that would swamp the small sizes.
      // Compiling the family's smallest structure first pays them outside the measurement.
      generator.size = minimum_size(request.family);
      run_compiler(*request.compiler, generate(request.family, generator).structure, options);
    }
    restart_peak_rss();
    // No time limit for the compiler itself: the parent kills the run at the limit, so that a
    // run past it is always a `timeout`, never an `undecided` that depends on the compiler.
    const CompileResult result = run_compiler(*request.compiler, structure, options);
    write_message(report_fd, fmt::format("result {} {:.17g}", to_string(result.status),
                                         result.statistics.seconds));
  } catch (const std::bad_alloc&) {
    write_message(report_fd, "error out of memory (std::bad_alloc)");
    exit_code = 3;
  } catch (const std::exception& e) {
    write_message(report_fd, "error " + one_line(e.what()));
    exit_code = 3;
  } catch (...) {
    write_message(report_fd, "error an exception of unknown type");
    exit_code = 3;
  }
  _exit(exit_code);
}

// What the parent learnt from the child's messages.
struct ChildReport {
  bool generated = false;
  std::uint64_t locations = 0;
  std::uint64_t bricks = 0;
  std::optional<RunStatus> status;
  double seconds = 0;
  std::string error;

  void read_line(std::string_view line) {
    const auto space = line.find(' ');
    const std::string_view kind = line.substr(0, space);
    const std::string rest(space == std::string_view::npos ? "" : line.substr(space + 1));
    if (kind == "generated") {
      generated = true;
      char* end = nullptr;
      locations = std::strtoull(rest.c_str(), &end, 10);
      bricks = std::strtoull(end, nullptr, 10);
    } else if (kind == "result") {
      const auto gap = rest.find(' ');
      status = run_status_from_string(std::string_view(rest).substr(0, gap));
      if (gap != std::string::npos) seconds = std::strtod(rest.c_str() + gap + 1, nullptr);
    } else if (kind == "error") {
      error = rest;
    }
  }
};

std::string describe_signal(int signal_number) {
  std::string text =
      fmt::format("killed by signal {} ({})", signal_number, strsignal(signal_number));
  if (signal_number == SIGKILL)
    text += "; not by the bench: maybe the kernel's out-of-memory killer";
  return text;
}

}  // namespace

RunRecord run_isolated(const RunRequest& request, const RunWatcher& watcher) {
  RunRecord record;
  record.compiler = request.compiler->name();
  record.family = to_string(request.family);
  record.size = request.size;
  record.run = request.run;
  record.seed = request.seed;

  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "termes-bench: pipe");
  std::fflush(nullptr);  // or the child's copy of unwritten output could appear twice
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    const int error = errno;
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    throw std::system_error(error, std::generic_category(), "termes-bench: fork");
  }
  if (child == 0) {
    close(pipe_fds[0]);
    run_child(request, pipe_fds[1], parent);
  }
  close(pipe_fds[1]);

  ChildReport report;
  std::string pending;  // bytes after the last complete line
  const auto started = Clock::now();
  Clock::time_point compile_started = started;
  Clock::time_point last_watch = started;
  bool killed_at_limit = false;
  double seconds_at_kill = 0;
  for (;;) {
    const auto now = Clock::now();
    const double compiling_for = report.generated ? seconds_between(compile_started, now) : 0;
    int wait_ms = 100;
    if (report.generated && !report.status && request.time_limit_seconds > 0 && !killed_at_limit) {
      const double remaining = request.time_limit_seconds - compiling_for;
      if (remaining <= 0) {
        kill(child, SIGKILL);
        killed_at_limit = true;
        seconds_at_kill = compiling_for;
      } else {
        wait_ms = std::clamp(static_cast<int>(std::ceil(remaining * 1000)), 1, 100);
      }
    }
    if (watcher && seconds_between(last_watch, now) >= 0.1) {
      last_watch = now;
      watcher(report.generated ? RunPhase::compiling : RunPhase::generating,
              report.generated ? compiling_for : seconds_between(started, now));
    }
    pollfd readable{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&readable, 1, wait_ms);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char chunk[4096];
    const ssize_t got = read(pipe_fds[0], chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // the child has exited (or closed the pipe)
    pending.append(chunk, static_cast<std::size_t>(got));
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos;) {
      const bool was_generated = report.generated;
      report.read_line(std::string_view(pending).substr(0, end));
      if (!was_generated && report.generated) compile_started = Clock::now();
      pending.erase(0, end + 1);
    }
  }
  close(pipe_fds[0]);
  const double ended_after = report.generated ? seconds_between(compile_started, Clock::now()) : 0;

  int wait_status = 0;
  rusage usage{};
  while (wait4(child, &wait_status, 0, &usage) < 0 && errno == EINTR) {
  }
  record.peak_rss_kb = static_cast<std::uint64_t>(usage.ru_maxrss);  // KiB on Linux
  record.locations = report.locations;
  record.bricks = report.bricks;

  const bool exited_cleanly = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
  const std::string phase = report.generated ? "" : "while generating the structure: ";
  if (report.status && exited_cleanly) {
    record.status = *report.status;
    record.seconds = report.seconds;
  } else if (killed_at_limit) {
    record.status = RunStatus::timeout;
    record.seconds = seconds_at_kill;
  } else {
    record.status = RunStatus::crash;
    record.seconds = ended_after;
    if (!report.error.empty())
      record.note = phase + report.error;
    else if (WIFSIGNALED(wait_status))
      record.note = phase + describe_signal(WTERMSIG(wait_status));
    else if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) != 0)
      record.note = phase + fmt::format("exited with status {}", WEXITSTATUS(wait_status));
    else
      record.note = phase + "ended without reporting a result";
  }
  return record;
}

}  // namespace termes::scaling
