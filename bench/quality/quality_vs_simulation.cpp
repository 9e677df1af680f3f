// How well the cheap construction-quality measures (termes/construction/construction_quality.hpp) predict
// the simulator: for small structures of several families, every distinct map the registered
// compilers return, with uniform and with optimised transition probabilities, the measures and
// the simulated construction (5 robots). Writes one CSV row per (structure, map, probabilities)
// and prints the correlations of log10(measure) with log10(mean simulated steps).
//   quality-vs-simulation [--runs K] [--csv FILE] [--structure FILE]...
// With --structure, only the given structure files are used (e.g. structures of other groups'
// simulators, converted to the text format; not in this repository).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bfd/registry.hpp"
#include "termes/construction/construction_quality.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/structure_format.hpp"

using namespace termes;

namespace {

struct Case {
  std::string family;  // a generator family, or "file"
  GeneratorOptions options;
  std::string path;  // for "file"
};

struct Row {
  std::string structure, compiler, probabilities;
  ConstructionQuality quality;
  double lower_bound = 0;
  double mean_steps = 0, mean_trips = 0;
  std::uint32_t completed = 0;
};

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

// Steps no construction along `map` can beat: one robot enters per step at most, so at least
// one step per brick; and every brick travels at least the shortest traversable start-to-exit
// path of the map, while the robots walk at most `robots` locations per step together.
double steps_lower_bound(const Structure& s, const Map& map, std::uint32_t robots) {
  std::vector<std::uint32_t> length(s.cell_count(), 0);  // locations on the shortest path to here
  std::vector<Index> queue{s.start()};
  length[s.start()] = 1;
  std::uint32_t shortest = 0;
  for (std::size_t head = 0; head < queue.size() && shortest == 0; ++head) {
    const Index v = queue[head];
    if (s.is_exit(v)) shortest = length[v];
    for (const Direction d : all_directions) {
      const Index n = s.neighbour(v, d);
      if (n == no_index || length[n] != 0 || !map.points(v, n) || !s.traversable(v, n)) continue;
      length[n] = length[v] + 1;
      queue.push_back(n);
    }
  }
  const double bricks = static_cast<double>(s.brick_count());
  return std::max(bricks, bricks * shortest / robots);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Construction-quality measures against the simulator");
  std::uint32_t runs = 3, robots = 5;
  std::string csv_path = "bench/results/quality/quality-vs-simulation.csv";
  app.add_option("--runs", runs, "simulation runs per map and probabilities")
      ->capture_default_str();
  app.add_option("--csv", csv_path, "where to write the rows")->capture_default_str();
  std::vector<std::string> structure_files;
  app.add_option("--structure", structure_files, "use these structure files instead");
  CLI11_PARSE(app, argc, argv);

  std::vector<Case> cases;
  for (const std::uint32_t size : {8u, 12u, 15u})
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      cases.push_back({"random-buildable", {size, seed, 3}, {}});
  for (const std::uint32_t size : {16u, 30u})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      GeneratorOptions o{size, seed, 4};
      o.holes = 0.05;
      cases.push_back({"terrain", o, {}});  // unbuildable ones have no map and drop out
    }
  cases.push_back({"flat", {10, 1, 1}, {}});
  if (!structure_files.empty()) {
    cases.clear();
    for (const std::string& path : structure_files) cases.push_back({"file", {}, path});
  }

  std::vector<Row> rows;
  for (const Case& c : cases) {
    const GeneratedStructure g =
        c.family == "file" ? GeneratedStructure{read_structure_file(c.path), std::nullopt, {}}
                           : generate(*family_from_string(c.family), c.options);
    const Structure& s = g.structure;
    const std::string name =
        c.family == "file" ? std::filesystem::path(c.path).stem().string()
                           : fmt::format("{}-{}-s{}", c.family, c.options.size, c.options.seed);
    // Every distinct map, named by all the compilers (and options) that return it, e.g.
    // "exact=location-csp"; "exact-any" is exact with --set objective=any (today's fast path).
    std::vector<std::pair<std::string, Map>> maps;
    const auto add_map = [&](const std::string& label, const Map& map) {
      for (auto& [labels, known] : maps)
        if (known == map) {
          labels += "=" + label;
          return;
        }
      maps.emplace_back(label, map);
    };
    for (const Compiler* compiler : builtin_compilers().compilers()) {
      CompileOptions options;
      options.time_limit_seconds = 10;
      const CompileResult result = run_compiler(*compiler, s, options);
      if (result.map) add_map(std::string(compiler->name()), *result.map);
      if (compiler->name() == "exact") {
        options.parameters["objective"] = "any";
        const CompileResult any = run_compiler(*compiler, s, options);
        if (any.map) add_map("exact-any", *any.map);
      }
    }
    if (g.witness) add_map("witness", *g.witness);
    for (const auto& [compiler, map] : maps) {
      const TransitionGraph graph(s, map);
      const TransitionProbabilities uniform = uniform_transition_probabilities(graph);
      OptimizationOptions optimization;
      optimization.method = OptimizationMethod::projected_gradient;
      optimization.max_iterations = 500;
      const VisitingObjective objective(graph, unit_demand(graph));
      const TransitionProbabilities optimised =
          optimize_transition_probabilities(objective, uniform, optimization).transition;
      for (const auto& [label, transition] :
           {std::pair<std::string, const TransitionProbabilities&>{"uniform", uniform},
            std::pair<std::string, const TransitionProbabilities&>{"optimised", optimised}}) {
        Row row{name, compiler, label, construction_quality(graph, s, transition, robots),
                steps_lower_bound(s, map, robots)};
        Map with = map;
        store_transition_probabilities(graph, transition, with);
        double steps = 0, trips = 0;
        for (std::uint32_t run = 1; run <= runs; ++run) {
          SimulationOptions simulation;
          simulation.robots = robots;
          simulation.seed = run;
          simulation.max_steps = 20'000'000;
          const SimulationResult r = simulate_construction(s, with, simulation);
          if (r.outcome != SimulationOutcome::completed) continue;
          ++row.completed;
          steps += static_cast<double>(r.steps);
          trips += static_cast<double>(r.trips);
        }
        if (row.completed == 0) continue;
        row.mean_steps = steps / row.completed;
        row.mean_trips = trips / row.completed;
        rows.push_back(row);
        std::cerr << fmt::format("{} {} {}: estimated {:.3g} steps, simulated {:.3g}\n", name,
                                 compiler, label, row.quality.estimated_steps, row.mean_steps);
      }
    }
  }

  std::ofstream csv(csv_path);
  csv << "structure,compilers,probabilities,smallest_visiting,trip_length,estimated_trips,"
         "estimated_steps,simulated_trips,simulated_steps,runs,steps_lower_bound\n";
  for (const Row& r : rows)
    csv << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g}\n",
                       r.structure, r.compiler, r.probabilities, r.quality.smallest_visiting,
                       r.quality.expected_trip_length, r.quality.estimated_trips,
                       r.quality.estimated_steps, r.mean_trips, r.mean_steps, r.completed,
                       r.lower_bound);

  // The goal: with optimised probabilities, the default compiler's map (exact) against the best
  // map of any compiler or option, and against the lower bound.
  fmt::print("optimised probabilities, mean simulated steps per structure:\n");
  fmt::print(
      "| structure | exact (default) | exact-any | best (whose) | exact / best | any / best | "
      "lower bound | exact / bound |\n|---|---|---|---|---|---|---|---|\n");
  std::vector<double> ratios;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && rows[i].structure == rows[i - 1].structure) continue;
    const Row *exact = nullptr, *any = nullptr, *best = nullptr;
    for (const Row& r : rows) {
      if (r.structure != rows[i].structure || r.probabilities != "optimised") continue;
      const std::string labels = "=" + r.compiler + "=";
      if (labels.find("=exact=") != std::string::npos) exact = &r;
      if (labels.find("=exact-any=") != std::string::npos) any = &r;
      if (!best || r.mean_steps < best->mean_steps) best = &r;
    }
    if (!exact || !best) continue;
    ratios.push_back(exact->mean_steps / best->mean_steps);
    // "-": exact-any found no map within the bench's 10 s, or its construction did not finish.
    fmt::print("| {} | {:.0f} | {} | {:.0f} ({}) | {:.2f} | {} | {:.0f} | {:.1f} |\n",
               rows[i].structure, exact->mean_steps,
               any ? fmt::format("{:.0f}", any->mean_steps) : "-", best->mean_steps, best->compiler,
               ratios.back(), any ? fmt::format("{:.2f}", any->mean_steps / best->mean_steps) : "-",
               exact->lower_bound, exact->mean_steps / exact->lower_bound);
  }
  std::sort(ratios.begin(), ratios.end());
  if (!ratios.empty())
    fmt::print("exact / best: median {:.2f}, worst {:.2f}, within 1.1 on {} of {}\n",
               ratios[ratios.size() / 2], ratios.back(),
               std::count_if(ratios.begin(), ratios.end(), [](double r) { return r <= 1.1; }),
               ratios.size());

  const auto log_of = [&](auto get) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(std::log10(get(r)));
    return v;
  };
  const auto simulated_steps = log_of([](const Row& r) { return r.mean_steps; });
  const auto simulated_trips = log_of([](const Row& r) { return r.mean_trips; });
  fmt::print("{} rows ({} structures); Pearson correlation of log10 values:\n", rows.size(),
             cases.size());
  fmt::print(
      "  estimated steps vs simulated steps: {:.3f}\n",
      pearson(log_of([](const Row& r) { return r.quality.estimated_steps; }), simulated_steps));
  fmt::print(
      "  estimated trips vs simulated trips: {:.3f}\n",
      pearson(log_of([](const Row& r) { return r.quality.estimated_trips; }), simulated_trips));
  fmt::print("  1 / smallest P_i vs simulated steps: {:.3f}\n",
             pearson(log_of([](const Row& r) { return 1 / r.quality.smallest_visiting; }),
                     simulated_steps));
  // Within each structure: does the estimate rank the maps and probabilities as the simulator
  // does? Pairs ordered the same way, among pairs whose simulated steps differ by 10% or more.
  std::size_t agree = 0, pairs = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      if (rows[i].structure != rows[j].structure) continue;
      const double a = rows[i].mean_steps, b = rows[j].mean_steps;
      if (std::max(a, b) < 1.1 * std::min(a, b)) continue;
      ++pairs;
      agree += (a < b) == (rows[i].quality.estimated_steps < rows[j].quality.estimated_steps);
    }
  fmt::print(
      "  same structure, simulated steps 10% or more apart: the estimate orders {} of {} "
      "pairs as the simulator does\n",
      agree, pairs);
  return 0;
}
