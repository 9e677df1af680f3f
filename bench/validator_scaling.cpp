// Measures the shared validator and the map JSON reader/writer on large maps (issue 2: "check a
// 16-million-location map in seconds"). Usage: validator-scaling [SIDE ...] (default 1024 4096).
// Prints one line per measurement; medians of 3 repetitions.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "termes/compilers/compiler.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/model/validator.hpp"

namespace {

template <typename F>
double median_seconds(int repetitions, F&& f) {
  std::vector<double> times;
  for (int k = 0; k < repetitions; ++k) {
    const auto begin = std::chrono::steady_clock::now();
    f();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

void measure(const std::vector<std::uint32_t>& sides) {
  for (const std::uint32_t n : sides) {
    for (const termes::Family family : {termes::Family::flat, termes::Family::random_buildable}) {
      const termes::GeneratedStructure g = termes::generate(family, {n, 1, 7});
      const double locations = static_cast<double>(g.structure.location_count());
      bool valid = false;
      const double validate =
          median_seconds(3, [&] { valid = termes::validate_map(g.structure, *g.witness).valid(); });
      std::string json;
      const double write =
          median_seconds(1, [&] { json = termes::format_map_json(g.structure, *g.witness); });
      bool same = false;
      const double read = median_seconds(
          1, [&] { same = termes::parse_map_json(json, "bench.json").map == *g.witness; });
      std::printf(
          "%-16s n=%-5u locations=%-9.0f validate=%.3f s (%.1f ns/location, %s)  "
          "json: %.0f MB, write %.2f s, read %.2f s (%s)  peak_rss=%.0f MB\n",
          termes::to_string(family), n, locations, validate, validate / locations * 1e9,
          valid ? "valid" : "INVALID", static_cast<double>(json.size()) / 1e6, write, read,
          same ? "round trip ok" : "ROUND TRIP DIFFERS",
          static_cast<double>(termes::peak_rss_kb()) / 1024.0);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The shared validator and the map JSON reader/writer on large flat and random "
      "buildable squares (medians of 3 validations)"};
  std::vector<std::uint32_t> sides{1024, 4096};
  app.add_option("sides", sides, "square sides")
      ->check(CLI::Range(2u, 65536u))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    measure(sides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "validator-scaling: %s\n", e.what());
    return 1;
  }
  return 0;
}
