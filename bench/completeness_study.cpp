// The completeness study: how often does breadth-first disassembly (Alg. 1, Sec. 6) fail on
// structures that are buildable, and do the complete compilers agree? Every structure of a class
// is decided by `exact` (certificates, Alg. 1, the face encoding on a SAT solver) and
// cross-checked with `sat`, with `location-csp` and `edge-csp` under a node limit, and with the
// removal-order search (the exact compiler's former complete phase) under a limit of 10^6
// removals; then the incomplete greedy policies are run on the buildable ones.
//
//   completeness-study [--class NAME] [--samples K] [--seed S] [--size N] [--holes F]
// Classes: 3x3 (every 3 x 3 grid, heights 1..3, every start, every corner exit: 629,856
// structures), 3x4 (heights 1..2, every start and corner exit), random4 / random5 (K random 4 x 4
// / 5 x 5 grids, heights 1..3, random start, random corner exit), holes5 (5 x 5 with holes,
// random start and exit), exits5 (5 x 5 with holes, random start, two or three exits) and
// terrain (K structures of the terrain family, --size and --holes, seeds from --seed).
// Prints counts, rates, and the smallest structures on which each greedy policy fails although a
// map exists and on which the removal-order search needs more than 10^6 removals.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bfd/greedy.hpp"
#include "bfd/registry.hpp"
#include "bfd/removal_search.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/random.hpp"

using namespace termes;

namespace {

// The greedy policies measured (all incomplete: a failure proves nothing).
const std::vector<bfd::GreedyPolicy> greedy_policies{bfd::GreedyPolicy::breadth_first,
                                                     bfd::GreedyPolicy::patient_fifo,
                                                     bfd::GreedyPolicy::farthest_from_start};

// The removal-order search's budget: beyond it, a structure counts as hard for the search.
constexpr std::uint64_t search_limit = 1'000'000;

struct Tally {
  std::uint64_t structures = 0, buildable = 0, unbuildable = 0, undecided = 0;
  std::uint64_t sat_disagreements = 0, sat_undecided = 0;
  std::uint64_t csp_disagreements = 0, csp_undecided = 0;
  std::uint64_t searched = 0, search_disagreements = 0, search_over_limit = 0;
  std::optional<Structure> smallest_over_limit;
  std::map<std::string, std::uint64_t> decided_by;         // exact's deciding phase
  std::map<std::string, std::uint64_t> certificate_kinds;  // among the unbuildable
  std::map<std::string, std::uint64_t> greedy_failures;    // on buildable structures
  std::map<std::string, std::optional<Structure>> smallest_failure;
};

std::string deciding_phase(const CompileResult& r) {
  for (const auto& [key, value] : r.statistics.extra)
    if (key.rfind("decided_by_", 0) == 0) return key.substr(11);
  return "limit";
}

void study(const Structure& s, Tally& tally) {
  const CompilerRegistry& registry = builtin_compilers();
  ++tally.structures;
  const CompileResult exact = run_compiler(*registry.find("exact"), s);
  ++tally.decided_by[deciding_phase(exact)];
  if (exact.status == CompileStatus::undecided) {
    ++tally.undecided;
    return;
  }
  const bool buildable = exact.status == CompileStatus::map;
  ++(buildable ? tally.buildable : tally.unbuildable);
  if (!buildable)
    if (const auto c = find_unbuildability_certificate(s))
      ++tally.certificate_kinds[to_string(c->kind)];
  CompileOptions quiet;
  quiet.parameters.emplace("explain-seconds", "0");
  const CompileResult sat = run_compiler(*registry.find("sat"), s, quiet);
  if (sat.status == CompileStatus::undecided)
    ++tally.sat_undecided;
  else if (sat.status != exact.status)
    ++tally.sat_disagreements;
  CompileOptions limited;
  limited.node_limit = 200000;
  for (const char* name : {"location-csp", "edge-csp"}) {
    const CompileResult r = run_compiler(*registry.find(name), s, limited);
    if (r.status == CompileStatus::undecided)
      ++tally.csp_undecided;
    else if (r.status != exact.status)
      ++tally.csp_disagreements;
  }
  // The removal-order search applies where the certificates it assumes find nothing.
  if (!check_exits(s) && !check_connected(s) && !check_biconnected(s)) {
    ++tally.searched;
    CompileOptions budget;
    budget.node_limit = search_limit + 1;
    StopCondition stop(budget);
    const bfd::RemovalSearchOutcome search = bfd::search_removal_order(s, stop);
    if (search.end == bfd::RemovalSearchEnd::stopped) {
      ++tally.search_over_limit;
      if (!tally.smallest_over_limit ||
          s.location_count() < tally.smallest_over_limit->location_count())
        tally.smallest_over_limit = s;
    } else if ((search.end == bfd::RemovalSearchEnd::found) != buildable) {
      ++tally.search_disagreements;
    }
  }
  if (!buildable) return;
  for (const bfd::GreedyPolicy policy : greedy_policies) {
    const std::string name = bfd::to_string(policy);
    if (bfd::greedy_disassembly(s, {}, policy).status == CompileStatus::map) continue;
    ++tally.greedy_failures[name];
    auto& smallest = tally.smallest_failure[name];
    if (!smallest || s.location_count() < smallest->location_count()) smallest = s;
  }
}

std::vector<Cell> corners(std::uint32_t rows, std::uint32_t cols) {
  return {{0, 0}, {0, cols - 1}, {rows - 1, 0}, {rows - 1, cols - 1}};
}

// Every grid of the size with heights 1..max_height, every start, every corner exit.
void exhaustive(std::uint32_t rows, std::uint32_t cols, Height max_h, Tally& tally) {
  const std::uint32_t cells = rows * cols;
  std::uint64_t codes = 1;
  for (std::uint32_t k = 0; k < cells; ++k) codes *= max_h;
  for (std::uint64_t code = 0; code < codes; ++code) {
    Structure base(rows, cols);
    std::uint64_t rest = code;
    for (Index i = 0; i < cells; ++i, rest /= max_h)
      base.set_height(i, static_cast<Height>(1 + rest % max_h));
    for (Index start = 0; start < cells; ++start)
      for (const Cell exit : corners(rows, cols)) {
        if (base.index(exit) == start) continue;
        Structure s = base;
        s.set_start(start);
        s.add_exit(s.index(exit));
        study(s, tally);
      }
  }
}

enum class Exits { corner, anywhere, several };

void sampled(std::uint32_t n, std::uint64_t samples, std::uint64_t seed, Exits exits,
             Tally& tally) {
  const bool holes = exits != Exits::corner;
  Random random(seed);
  for (std::uint64_t k = 0; k < samples; ++k) {
    Structure s(n, n);
    for (Index i = 0; i < s.cell_count(); ++i)
      s.set_height(i,
                   holes && random.below(6) == 0 ? 0 : static_cast<Height>(random.between(1, 3)));
    std::vector<Index> locations;
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i)) locations.push_back(i);
    if (locations.size() < 2) continue;
    const Index start = locations[random.below(locations.size())];
    s.set_start(start);
    if (exits != Exits::several) {
      Index exit = start;
      while (exit == start)
        exit = exits == Exits::corner ? s.index(corners(n, n)[random.below(4)])
                                      : locations[random.below(locations.size())];
      s.add_exit(exit);
    } else {
      // Two or three exits, drawn among the locations that can be exits at all (no two
      // opposite neighbours: Property 2 at an exit), or nearly every structure would only
      // exercise that certificate.
      std::vector<Index> candidates;
      for (const Index i : locations)
        if (i != start && !s.between_two_neighbours(i)) candidates.push_back(i);
      const std::size_t wanted = 2 + random.below(2);
      if (candidates.size() < wanted) continue;
      for (std::size_t e = 0; e < wanted; ++e) {
        const std::size_t k = e + random.below(candidates.size() - e);
        std::swap(candidates[e], candidates[k]);
        s.add_exit(candidates[e]);
      }
    }
    study(s, tally);
  }
}

void terrain(std::uint32_t n, double holes, std::uint64_t samples, std::uint64_t seed,
             Tally& tally) {
  for (std::uint64_t k = 0; k < samples; ++k) {
    GeneratorOptions options;
    options.size = n;
    options.seed = seed + k;
    options.holes = holes;
    study(generate(Family::terrain, options).structure, tally);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Completeness study: how often breadth-first disassembly fails on buildable structures"};
  std::string class_name = "3x3";
  std::uint64_t samples = 20000, seed = 1;
  std::uint32_t size = 10;
  double holes = 0.05;
  app.add_option("--class", class_name, "3x3, 3x4, random4, random5, holes5, exits5 or terrain")
      ->check(CLI::IsMember({"3x3", "3x4", "random4", "random5", "holes5", "exits5", "terrain"}))
      ->capture_default_str();
  app.add_option("--size", size, "terrain: side of the grid")->capture_default_str();
  app.add_option("--holes", holes, "terrain: density of holes and cliffs")->capture_default_str();
  app.add_option("--samples", samples, "structures for the random classes")->capture_default_str();
  app.add_option("--seed", seed, "seed for the random classes")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto begin = std::chrono::steady_clock::now();
  Tally tally;
  if (class_name == "3x3")
    exhaustive(3, 3, 3, tally);
  else if (class_name == "3x4")
    exhaustive(3, 4, 2, tally);
  else if (class_name == "random4")
    sampled(4, samples, seed, Exits::corner, tally);
  else if (class_name == "random5")
    sampled(5, samples, seed, Exits::corner, tally);
  else if (class_name == "holes5")
    sampled(5, samples, seed, Exits::anywhere, tally);
  else if (class_name == "exits5")
    sampled(5, samples, seed, Exits::several, tally);
  else
    terrain(size, holes, samples, seed, tally);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  std::printf("class %s: %llu structures in %.1f s\n", class_name.c_str(),
              static_cast<unsigned long long>(tally.structures), seconds);
  std::printf("  buildable %llu, unbuildable %llu, undecided %llu\n",
              static_cast<unsigned long long>(tally.buildable),
              static_cast<unsigned long long>(tally.unbuildable),
              static_cast<unsigned long long>(tally.undecided));
  std::printf("  sat: %llu disagreements, %llu undecided\n",
              static_cast<unsigned long long>(tally.sat_disagreements),
              static_cast<unsigned long long>(tally.sat_undecided));
  std::printf("  CSP compilers (node limit 200000): %llu disagreements, %llu undecided runs\n",
              static_cast<unsigned long long>(tally.csp_disagreements),
              static_cast<unsigned long long>(tally.csp_undecided));
  std::printf(
      "  removal-order search (limit %llu removals): %llu searched, %llu disagreements, "
      "%llu over the limit\n",
      static_cast<unsigned long long>(search_limit),
      static_cast<unsigned long long>(tally.searched),
      static_cast<unsigned long long>(tally.search_disagreements),
      static_cast<unsigned long long>(tally.search_over_limit));
  if (tally.smallest_over_limit)
    std::printf("  smallest structure needing more (%zu locations):\n%s",
                tally.smallest_over_limit->location_count(),
                format_structure(*tally.smallest_over_limit).c_str());
  std::printf("  exact decided by:");
  for (const auto& [phase, count] : tally.decided_by)
    std::printf(" %s %llu;", phase.c_str(), static_cast<unsigned long long>(count));
  std::printf("\n  certificates among the unbuildable:");
  std::uint64_t certified = 0;
  for (const auto& [kind, count] : tally.certificate_kinds) {
    std::printf(" %s %llu;", kind.c_str(), static_cast<unsigned long long>(count));
    certified += count;
  }
  std::printf(" none (search needed) %llu\n",
              static_cast<unsigned long long>(tally.unbuildable - certified));
  for (const bfd::GreedyPolicy policy : greedy_policies) {
    const std::string name = bfd::to_string(policy);
    const std::uint64_t failures = tally.greedy_failures[name];
    std::printf("  %s fails on %llu of %llu buildable (%.3f%%)\n", name.c_str(),
                static_cast<unsigned long long>(failures),
                static_cast<unsigned long long>(tally.buildable),
                tally.buildable
                    ? 100.0 * static_cast<double>(failures) / static_cast<double>(tally.buildable)
                    : 0.0);
    if (const auto& smallest = tally.smallest_failure[name])
      std::printf("  smallest such structure (%zu locations):\n%s", smallest->location_count(),
                  format_structure(*smallest).c_str());
  }
  return 0;
}
