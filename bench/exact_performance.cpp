// The performance targets of the exact compiler (issue 6), measured in one process:
//  - time of `exact` divided by time of `bfd-planar` on structures where breadth-first
//    disassembly succeeds (flat and random-buildable squares), runs interleaved, medians;
//  - seconds to decide random-buildable, random-unbuildable and rafts squares of growing size,
//    with the time limit of the target (10 s), and the fraction decided.
// Usage: exact-performance [--repetitions K] [--seeds K] [--sizes LIST]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bfd/registry.hpp"
#include "termes/generators/generators.hpp"

using namespace termes;

namespace {

double seconds_of(const Compiler& compiler, const Structure& s, const CompileOptions& options,
                  CompileStatus* status = nullptr) {
  const auto begin = std::chrono::steady_clock::now();
  const CompileResult r = compiler.compile(s, options);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (status) *status = r.status;
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Performance targets of the exact compiler"};
  int repetitions = 7, seeds = 5;
  std::vector<std::uint32_t> sizes{100, 300, 1000};
  app.add_option("--repetitions", repetitions, "interleaved runs per structure for the ratio")
      ->capture_default_str();
  app.add_option("--seeds", seeds, "structures per random family and size")->capture_default_str();
  app.add_option("--sizes", sizes, "square sides")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const Compiler& exact = *builtin_compilers().find("exact");
  const Compiler& planar = *builtin_compilers().find("bfd-planar");

  std::printf("# exact / bfd-planar where breadth-first disassembly succeeds (medians of %d)\n",
              repetitions);
  for (const std::uint32_t n : sizes)
    for (const Family family : {Family::flat, Family::random_buildable}) {
      const Structure s = generate(family, {n, 1, 7}).structure;
      std::vector<double> a, b;
      for (int k = 0; k < repetitions; ++k) {
        a.push_back(seconds_of(planar, s, {}));
        b.push_back(seconds_of(exact, s, {}));
      }
      std::printf("%-18s n=%-5u bfd-planar %.4f s  exact %.4f s  ratio %.3f\n", to_string(family),
                  n, median(a), median(b), median(b) / median(a));
      std::fflush(stdout);
    }

  std::printf("# deciding with a 10 s limit: family, n, decided/structures, median s, max s\n");
  CompileOptions limited;
  limited.time_limit_seconds = 10;
  for (const std::uint32_t n : sizes)
    for (const Family family :
         {Family::random_buildable, Family::random_unbuildable, Family::rafts}) {
      std::vector<double> times;
      int decided = 0;
      const int count = family == Family::rafts ? 1 : seeds;
      for (int seed = 1; seed <= count; ++seed) {
        const Structure s = generate(family, {n, static_cast<std::uint64_t>(seed), 7}).structure;
        CompileStatus status{};
        times.push_back(seconds_of(exact, s, limited, &status));
        decided += status != CompileStatus::undecided;
      }
      std::printf("%-18s n=%-5u locations=%-8u decided %d/%d  median %.3f s  max %.3f s\n",
                  to_string(family), n, n * n, decided, count, median(times),
                  *std::max_element(times.begin(), times.end()));
      std::fflush(stdout);
    }
  return 0;
}
