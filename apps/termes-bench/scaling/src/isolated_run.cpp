#include "scaling/isolated_run.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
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

#include "termes/io/structure_format.hpp"

// mimalloc's "return what is free to the system", if the program is linked with mimalloc
// (TERMES_MIMALLOC); a weak declaration, so that a program without it gets a null pointer.
extern "C" void mi_collect(bool force) __attribute__((weak));

namespace termes::scaling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Writes all of `bytes`; false if the reader has gone.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// The two children of a run share one report pipe, one line per message (each line is a single
// write below PIPE_BUF, so the lines of the two never interleave):
//   "generator-error MESSAGE"     the generator: an exception ended generation
//   "generated LOCATIONS BRICKS"  the compiling child has the structure; compilation starts now
//   "result STATUS SECONDS"       run_compiler returned (and the validator accepted any map)
//   "error MESSAGE"               the compiling child: an exception ended the run
// MESSAGE is made one line and cut to fit one write.
void write_message(int fd, const std::string& message) {
  // A failed write means the parent is gone: there is nothing to report to.
  write_all(fd, message.substr(0, PIPE_BUF - 1) + '\n');
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// Reads until end of file.
std::string read_all(int fd) {
  std::string bytes;
  char chunk[65536];
  for (;;) {
    const ssize_t n = read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return bytes;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
}

// The peak memory of a run is that of compiling and validating (with the structure in memory),
// not of reading the structure's text or of the warm-up. So freed memory goes back to the system
// (mimalloc keeps it resident otherwise, and malloc_trim is glibc's alone: 4 MB of the 20 MB of
// bfd-planar at 10^6 locations) and the high-water mark restarts from the current resident set
// (Linux >= 4.0, proc(5) "clear_refs" value 5). Where that file cannot be written, the peak of
// the whole compiling child is reported instead.
void restart_peak_rss() {
  if (mi_collect) mi_collect(true);
  malloc_trim(0);
  const int fd = open("/proc/self/clear_refs", O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  [[maybe_unused]] const ssize_t written = write(fd, "5", 1);
  close(fd);
}

// Runs `work` in a child; an exception it throws is reported as "KIND MESSAGE" (KIND "error" or
// "generator-error"). Returns the child's exit status: 0, or 3 after an exception.
template <typename Work>
int reporting_exceptions(int report_fd, std::string_view kind, Work&& work) {
  const auto report = [&](const std::string& what) {
    write_message(report_fd, fmt::format("{} {}", kind, what));
    return 3;
  };
  try {
    work();
    return 0;
  } catch (const std::bad_alloc&) {
    return report("out of memory (std::bad_alloc)");
  } catch (const std::exception& e) {
    return report(one_line(e.what()));
  } catch (...) {
    return report("an exception of unknown type");
  }
}

// What both children do first. If the bench itself is killed (Ctrl-C, a cluster's time limit),
// the run goes with it. Compilers must not print; should one do so anyway, keep it out of the
// CSV on stdout.
void enter_child(const RunRequest& request, pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  if (request.memory_limit_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(request.memory_limit_mb) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
}

GeneratorOptions generator_options(const RunRequest& request) {
  GeneratorOptions generator;
  generator.size = request.size;
  generator.seed = request.seed;
  generator.max_height = request.max_height;
  generator.holes = request.holes;
  generator.exits = request.exits;
  generator.start = request.start;
  generator.bridges = request.bridges;
  return generator;
}

// The generating child. It writes the structure to `structure_fd` in the text format, after a
// line with the text's length in bytes, so that the compiling child can tell a complete
// structure from a generator that died while writing. Runs in the forked child and never
// returns; only _exit, because the parent's buffered output and static objects are the
// parent's.
[[noreturn]] void run_generator(const RunRequest& request, int structure_fd, int report_fd,
                                pid_t parent) {
  enter_child(request, parent);
  // A compiling child that has died closes the pipe; the run's report is then its own.
  std::signal(SIGPIPE, SIG_IGN);
  _exit(reporting_exceptions(report_fd, "generator-error", [&] {
    const std::string text =
        format_structure(generate(request.family, generator_options(request)).structure);
    write_all(structure_fd, fmt::format("{}\n", text.size()));
    write_all(structure_fd, text);
  }));
}

// The structure the generating child wrote, or nothing if it wrote less than it announced (it
// failed, and says why itself).
std::optional<Structure> receive_structure(int structure_fd) {
  const std::string bytes = read_all(structure_fd);
  const auto newline = bytes.find('\n');
  if (newline == std::string::npos) return std::nullopt;
  const std::size_t length = std::strtoull(bytes.c_str(), nullptr, 10);
  if (bytes.size() - newline - 1 != length) return std::nullopt;
  return parse_structure(std::string_view(bytes).substr(newline + 1), "the generated structure");
}

// The compiling child: a fork of the bench, not of the generator, so that the compiler starts
// from the heap of a process that has done nothing yet, as `termes compile` does. Inside the
// generator's process a compiler would find the memory the certificate search left behind
// already mapped (mimalloc keeps it), its times would depend on the allocator's state after
// generation, and its peak would be the generator's (results.md, "A fresh process for every
// compile"). Never returns.
[[noreturn]] void run_compiling_child(const RunRequest& request, int structure_fd, int report_fd,
                                      pid_t parent) {
  enter_child(request, parent);
  _exit(reporting_exceptions(report_fd, "error", [&] {
    std::optional<Structure> structure = receive_structure(structure_fd);
    close(structure_fd);
    if (!structure) _exit(4);
    write_message(report_fd, fmt::format("generated {} {}", structure->location_count(),
                                         structure->brick_count()));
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
      GeneratorOptions smallest = generator_options(request);
      smallest.size = minimum_size(request.family);
      // One exit: the smallest grids have no room for more everywhere, and the warm-up only
      // has to run the compiler once.
      smallest.exits = 1;
      run_compiler(*request.compiler, generate(request.family, smallest).structure, options);
    }
    restart_peak_rss();
    // No time limit for the compiler itself: the parent kills the run at the limit, so that a
    // run past it is always a `timeout`, never an `undecided` that depends on the compiler.
    const CompileResult result = run_compiler(*request.compiler, *structure, options);
    write_message(report_fd, fmt::format("result {} {:.17g}", to_string(result.status),
                                         result.statistics.seconds));
  }));
}

// What the parent learnt from the children's messages.
struct ChildReport {
  bool generated = false;
  std::uint64_t locations = 0;
  std::uint64_t bricks = 0;
  std::optional<RunStatus> status;
  double seconds = 0;
  std::string error;
  std::string generator_error;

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
    } else if (kind == "generator-error") {
      generator_error = rest;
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

// Why a child ended badly, from its own message or else its wait status; empty if it exited 0.
std::string describe_failure(const std::string& message, int wait_status) {
  if (!message.empty()) return message;
  if (WIFSIGNALED(wait_status)) return describe_signal(WTERMSIG(wait_status));
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) != 0)
    return fmt::format("exited with status {}", WEXITSTATUS(wait_status));
  return "";
}

void close_both(const int fds[2]) {
  close(fds[0]);
  close(fds[1]);
}

// Forks a child that runs `body` (which never returns); throws std::system_error if it cannot.
template <typename Body>
pid_t fork_child(Body&& body) {
  std::fflush(nullptr);  // or the child's copy of unwritten output could appear twice
  const pid_t child = fork();
  if (child < 0) throw std::system_error(errno, std::generic_category(), "termes-bench: fork");
  if (child == 0) body();
  return child;
}

}  // namespace

RunRecord run_isolated(const RunRequest& request, const RunWatcher& watcher) {
  RunRecord record;
  record.compiler = request.compiler->name();
  record.family = to_string(request.family);
  record.size = request.size;
  record.run = request.run;
  record.seed = request.seed;

  // Two children: one generates the structure and passes it on through `structure_pipe`, the
  // other compiles it; both report through `report_pipe`.
  int report_pipe[2];
  int structure_pipe[2];
  if (pipe2(report_pipe, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "termes-bench: pipe");
  if (pipe2(structure_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    close_both(report_pipe);
    throw std::system_error(error, std::generic_category(), "termes-bench: pipe");
  }
  const pid_t parent = getpid();
  pid_t generator = -1;
  pid_t compiler = -1;
  try {
    generator = fork_child([&] {
      close(report_pipe[0]);
      close(structure_pipe[0]);
      run_generator(request, structure_pipe[1], report_pipe[1], parent);
    });
    compiler = fork_child([&] {
      close(report_pipe[0]);
      close(structure_pipe[1]);
      run_compiling_child(request, structure_pipe[0], report_pipe[1], parent);
    });
  } catch (...) {
    close_both(report_pipe);
    close_both(structure_pipe);
    if (generator > 0) {
      kill(generator, SIGKILL);
      while (waitpid(generator, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
    throw;
  }
  close_both(structure_pipe);
  close(report_pipe[1]);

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
        kill(compiler, SIGKILL);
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
    pollfd readable{report_pipe[0], POLLIN, 0};
    const int ready = poll(&readable, 1, wait_ms);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char chunk[4096];
    const ssize_t got = read(report_pipe[0], chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // both children have exited (or closed the pipe)
    pending.append(chunk, static_cast<std::size_t>(got));
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos;) {
      const bool was_generated = report.generated;
      report.read_line(std::string_view(pending).substr(0, end));
      if (!was_generated && report.generated) compile_started = Clock::now();
      pending.erase(0, end + 1);
    }
  }
  close(report_pipe[0]);
  const double ended_after = report.generated ? seconds_between(compile_started, Clock::now()) : 0;

  int generator_status = 0;
  while (waitpid(generator, &generator_status, 0) < 0 && errno == EINTR) {
  }
  int compiler_status = 0;
  rusage usage{};
  while (wait4(compiler, &compiler_status, 0, &usage) < 0 && errno == EINTR) {
  }
  // The compiling child's peak alone: the generator's memory (the certificates of the
  // unbuildable families take far more than most compilers) is not the run's.
  record.peak_rss_kb = static_cast<std::uint64_t>(usage.ru_maxrss);  // KiB on Linux
  record.locations = report.locations;
  record.bricks = report.bricks;

  const bool exited_cleanly = WIFEXITED(compiler_status) && WEXITSTATUS(compiler_status) == 0;
  if (report.status && exited_cleanly) {
    record.status = *report.status;
    record.seconds = report.seconds;
  } else if (killed_at_limit) {
    record.status = RunStatus::timeout;
    record.seconds = seconds_at_kill;
  } else {
    record.status = RunStatus::crash;
    record.seconds = ended_after;
    std::string reason;
    if (!report.generated) {
      // The generator's own failure explains a compiling child that never had a structure.
      reason = describe_failure(report.generator_error, generator_status);
      if (!reason.empty()) reason = "while generating the structure: " + reason;
    }
    if (reason.empty()) {
      reason = describe_failure(report.error, compiler_status);
      if (!report.generated && !reason.empty())
        reason = "while receiving the generated structure: " + reason;
    }
    record.note = reason.empty() ? "ended without reporting a result" : reason;
  }
  return record;
}

}  // namespace termes::scaling
