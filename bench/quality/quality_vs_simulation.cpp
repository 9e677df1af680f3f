// How well the cheap construction-quality measures (termes/construction_quality.hpp) predict
// the simulator: for small structures of several families, every distinct map the registered
// compilers return, with uniform and with optimised transition probabilities, the measures and
// the simulated construction (5 robots). Writes one CSV row per (structure, map, probabilities)
// and prints the correlations of log10(measure) with log10(mean simulated steps).
//   quality-vs-simulation [--runs K] [--csv FILE]
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "termes/construction_quality.hpp"
#include "termes/generators.hpp"
#include "termes/optimization.hpp"
#include "termes/probabilities.hpp"
#include "termes/simulation.hpp"

using namespace termes;

namespace {

struct Case {
  std::string family;
  GeneratorOptions options;
};

struct Row {
  std::string structure, compiler, probabilities;
  ConstructionQuality quality;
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Construction-quality measures against the simulator");
  std::uint32_t runs = 3, robots = 5;
  std::string csv_path = "bench/results/quality/quality-vs-simulation.csv";
  app.add_option("--runs", runs, "simulation runs per map and probabilities")->capture_default_str();
  app.add_option("--csv", csv_path, "where to write the rows")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<Case> cases;
  for (const std::uint32_t size : {8u, 12u})
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
      cases.push_back({"random-buildable", {size, seed, 3}});
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    GeneratorOptions o{16, seed, 4};
    o.holes = 0.05;
    cases.push_back({"terrain", o});
  }
  cases.push_back({"flat", {10, 1, 1}});

  std::vector<Row> rows;
  for (const Case& c : cases) {
    const GeneratedStructure g = generate(*family_from_string(c.family), c.options);
    const Structure& s = g.structure;
    const std::string name = fmt::format("{}-{}-s{}", c.family, c.options.size, c.options.seed);
    std::vector<std::pair<std::string, Map>> maps;
    for (const Compiler* compiler : builtin_compilers().compilers()) {
      CompileOptions options;
      options.time_limit_seconds = 10;
      const CompileResult result = run_compiler(*compiler, s, options);
      if (!result.map) continue;
      const bool seen = std::any_of(maps.begin(), maps.end(),
                                    [&](const auto& m) { return m.second == *result.map; });
      if (!seen) maps.emplace_back(std::string(compiler->name()), *result.map);
    }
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
        Row row{name, compiler, label, construction_quality(graph, s, transition, robots)};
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
  csv << "structure,compiler,probabilities,smallest_visiting,trip_length,estimated_trips,"
         "estimated_steps,simulated_trips,simulated_steps,runs\n";
  for (const Row& r : rows)
    csv << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", r.structure,
                       r.compiler, r.probabilities, r.quality.smallest_visiting,
                       r.quality.expected_trip_length, r.quality.estimated_trips,
                       r.quality.estimated_steps, r.mean_trips, r.mean_steps, r.completed);

  const auto log_of = [&](auto get) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(std::log10(get(r)));
    return v;
  };
  const auto simulated_steps = log_of([](const Row& r) { return r.mean_steps; });
  const auto simulated_trips = log_of([](const Row& r) { return r.mean_trips; });
  fmt::print("{} rows ({} structures); Pearson correlation of log10 values:\n", rows.size(),
             cases.size());
  fmt::print("  estimated steps vs simulated steps: {:.3f}\n",
             pearson(log_of([](const Row& r) { return r.quality.estimated_steps; }),
                     simulated_steps));
  fmt::print("  estimated trips vs simulated trips: {:.3f}\n",
             pearson(log_of([](const Row& r) { return r.quality.estimated_trips; }),
                     simulated_trips));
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
  fmt::print("  same structure, simulated steps 10% or more apart: the estimate orders {} of {} "
             "pairs as the simulator does\n",
             agree, pairs);
  return 0;
}
