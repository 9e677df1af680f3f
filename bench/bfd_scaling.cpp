// bfd-scaling: the BFD compilers (Sec. 6) on flat n x n squares (Fig. 4.A), against the targets of
// the BFD issue. Every map is checked by the shared validator; times are wall-clock and process
// CPU seconds of Compiler::compile alone (no validation), medians of --runs runs.
//
//   bfd-scaling [--runs K] [CASE ...]    CASE: planar, planar-4096, bfd, bfd0, ratio (default: all)
//
//   planar       bfd-planar on 250^2 ... 2000^2: seconds and the log-log slope
//   planar-4096  bfd-planar on 4096^2 (16.7 M locations): seconds and peak memory per location
//   bfd          bfd on 250^2 ... 1000^2
//   bfd0         bfd0 on 32^2 ... 316^2 (10^5 locations): seconds and the log-log slope
//   ratio        bfd-planar time / one plain breadth-first traversal of the same structure
//                (1000^2 and 4096^2), both measured in this process
//
// Peak memory is the process's peak resident set (getrusage) right after the 4096^2 compilation,
// before validation; run `bfd-scaling planar-4096` alone for a clean figure.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bfd/disassembly.hpp"
#include "bfd/registry.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/generators/generators.hpp"
#include "termes/model/validator.hpp"

namespace {

using namespace termes;

// Wall-clock and CPU time (of this process) of one measured piece of work. The machine is
// shared: CPU time shows the work itself when other jobs compete for the cores.
struct Seconds {
  double wall = 0, cpu = 0;
};
class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(std::clock()) {}
  Seconds elapsed() const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count(),
            static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC};
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  std::clock_t cpu_;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// Least-squares slope of log(seconds) against log(locations).
double log_log_slope(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : points) {
    const double lx = std::log(x), ly = std::log(y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double n = static_cast<double>(points.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

Structure flat(std::uint32_t n) { return generate(Family::flat, {n, 1, 1}).structure; }

Seconds median_compile_seconds(const char* name, const Structure& s, int runs) {
  const Compiler& compiler = *builtin_compilers().find(name);
  std::vector<double> wall, cpu;
  for (int k = 0; k < runs; ++k) {
    const Stopwatch watch;
    const CompileResult r = compiler.compile(s, {});
    const Seconds t = watch.elapsed();
    wall.push_back(t.wall), cpu.push_back(t.cpu);
    if (r.status != CompileStatus::map || !validate_map(s, *r.map).valid())
      throw std::runtime_error(std::string(name) + " did not return a valid map");
  }
  return {median(wall), median(cpu)};
}

// One plain breadth-first traversal from the start over traversable edges: a byte per cell for
// "seen", a vector as the queue, the same neighbour lookup as the compilers. Returns seconds.
Seconds plain_breadth_first_seconds(const Structure& s, std::size_t& reached) {
  const Stopwatch watch;
  std::vector<std::uint8_t> seen(s.cell_count(), 0);
  std::vector<Index> queue;
  queue.reserve(s.location_count());
  queue.push_back(s.start());
  seen[s.start()] = 1;
  const bfd::GridNeighbours neighbours(s);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Index v = queue[head];
    for (const Index n : neighbours(v))
      if (n != no_index && !seen[n] && s.traversable(v, n)) seen[n] = 1, queue.push_back(n);
  }
  reached = queue.size();
  return watch.elapsed();
}

void print_header(const char* title) { std::printf("\n## %s\n", title); }

void scaling(const char* name, const std::vector<std::uint32_t>& sizes, int runs) {
  std::printf("%-12s %10s %12s %12s %12s\n", "compiler", "n x n", "locations", "median wall",
              "median cpu");
  std::vector<std::pair<double, double>> wall_points, cpu_points;
  for (const std::uint32_t n : sizes) {
    const Structure s = flat(n);
    const Seconds t = median_compile_seconds(name, s, runs);
    const auto locations = static_cast<double>(s.location_count());
    wall_points.emplace_back(locations, t.wall);
    cpu_points.emplace_back(locations, t.cpu);
    std::printf("%-12s %10s %12zu %12.4f %12.4f\n", name, (std::to_string(n) + "^2").c_str(),
                s.location_count(), t.wall, t.cpu);
    std::fflush(stdout);
  }
  if (wall_points.size() >= 2)
    std::printf("%-12s log-log slope of time against locations: %.2f (wall), %.2f (cpu)\n", name,
                log_log_slope(wall_points), log_log_slope(cpu_points));
}

void planar_4096(int runs) {
  const std::uint32_t n = 4096;
  const Structure s = flat(n);
  const std::uint64_t before_kb = peak_rss_kb();
  const Compiler& compiler = *builtin_compilers().find("bfd-planar");
  std::vector<double> wall, cpu;
  std::uint64_t peak_kb = 0;
  for (int k = 0; k < runs; ++k) {
    const Stopwatch watch;
    const CompileResult r = compiler.compile(s, {});
    const Seconds t = watch.elapsed();
    wall.push_back(t.wall), cpu.push_back(t.cpu);
    peak_kb = std::max(peak_kb, peak_rss_kb());  // before validation
    if (r.status != CompileStatus::map || !validate_map(s, *r.map).valid())
      throw std::runtime_error("bfd-planar did not return a valid map on 4096^2");
  }
  const double locations = static_cast<double>(s.location_count());
  std::printf("bfd-planar   4096^2 %zu locations: median %.3f s wall, %.3f s cpu over %d runs\n",
              s.location_count(), median(wall), median(cpu), runs);
  std::printf(
      "peak RSS after compiling (before validation): %llu KiB = %.1f bytes/location "
      "(of which before compiling, structure and generator: %llu KiB = %.1f "
      "bytes/location)\n",
      static_cast<unsigned long long>(peak_kb), peak_kb * 1024.0 / locations,
      static_cast<unsigned long long>(before_kb), before_kb * 1024.0 / locations);
}

void ratio(const std::vector<std::uint32_t>& sizes, int runs) {
  std::printf("%10s %18s %18s %14s\n", "n x n", "bfd-planar wall/cpu", "plain BFS wall/cpu",
              "ratio wall/cpu");
  for (const std::uint32_t n : sizes) {
    const Structure s = flat(n);
    std::vector<double> planar_wall, planar_cpu, bfs_wall, bfs_cpu;
    std::size_t reached = 0;
    for (int k = 0; k < runs; ++k) {  // interleaved, so both see the same machine load
      const Seconds bfs = plain_breadth_first_seconds(s, reached);
      const Seconds planar = median_compile_seconds("bfd-planar", s, 1);
      bfs_wall.push_back(bfs.wall), bfs_cpu.push_back(bfs.cpu);
      planar_wall.push_back(planar.wall), planar_cpu.push_back(planar.cpu);
    }
    if (reached != s.location_count()) throw std::runtime_error("BFS did not reach everything");
    std::printf("%10s %9.4f/%-8.4f %9.4f/%-8.4f %6.2f/%-6.2f\n", (std::to_string(n) + "^2").c_str(),
                median(planar_wall), median(planar_cpu), median(bfs_wall), median(bfs_cpu),
                median(planar_wall) / median(bfs_wall), median(planar_cpu) / median(bfs_cpu));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The BFD compilers on flat squares against the targets of their issue "
      "(docs/results.md)"};
  int runs = 5;
  std::vector<std::string> cases{"planar-4096", "planar", "bfd", "bfd0", "ratio"};
  app.add_option("--runs", runs, "runs per size; the median is reported")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("cases", cases,
                 "planar: bfd-planar 250^2..2000^2; planar-4096: bfd-planar on 4096^2 and its "
                 "peak memory; bfd: 250^2..1000^2; bfd0: up to 10^5 locations; ratio: "
                 "bfd-planar / one plain breadth-first traversal")
      ->check(CLI::IsMember({"planar", "planar-4096", "bfd", "bfd0", "ratio"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    for (const std::string& c : cases) {
      if (c == "planar") {
        print_header("bfd-planar on flat squares (target: 1000^2 in <= 1 s)");
        scaling("bfd-planar", {250, 500, 1000, 2000}, runs);
      } else if (c == "planar-4096") {
        print_header("bfd-planar on 4096^2 (targets: <= 30 s, <= 100 bytes per location)");
        planar_4096(std::min(runs, 3));
      } else if (c == "bfd") {
        print_header("bfd on flat squares (target: 1000^2 in <= 10 s)");
        scaling("bfd", {250, 500, 1000}, runs);
      } else if (c == "bfd0") {
        print_header("bfd0 on flat squares up to 10^5 locations (expected slope ~2)");
        scaling("bfd0", {32, 45, 64, 90, 128, 181, 256, 316}, std::min(runs, 3));
      } else if (c == "ratio") {
        print_header("bfd-planar / one plain breadth-first traversal (target: <= 10)");
        ratio({1000, 4096}, runs);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bfd-scaling: %s\n", e.what());
    return 1;
  }
  return 0;
}
