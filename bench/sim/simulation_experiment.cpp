// The experiment of Sec. 8 (Fig. 5 of Deng, Hua, Napp, Petersen): how much optimised transition
// probabilities speed up construction by 5 robots on a 15 x 15 random structure, with heatmaps
// of the visiting probabilities before and after; SLSQP against projected gradient on the same
// maps; the height-aware objective; the scaling of the projected gradient to 10^5 edges.
// Writes CSV, JSON maps and SVG heatmaps into --output-dir and a Markdown summary to stdout.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bfd/registry.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/probability_heatmap.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

namespace fs = std::filesystem;
using namespace termes;

namespace {

struct Settings {
  fs::path output_dir = "bench/results/sim";
  std::uint32_t size = 15;
  std::uint64_t seed = 5;
  Height max_height = 3;
  Height tall_max_height = 6;
  std::uint32_t robots = 5;
  std::uint32_t runs = 10;
  std::vector<std::uint32_t> compare_sizes{8, 12, 15, 20};
  std::vector<std::uint32_t> scaling_sizes{50, 100, 230};
  std::string compiler = "bfd-planar";
  std::uint64_t replan_every = 25;
  double scaling_time_limit = 300;  // seconds per optimisation in the SLSQP-vs-gradient table
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
}

double smallest_visit(const TransitionGraph& graph, std::span<const double> transition) {
  const auto visiting = visiting_probabilities(graph, transition);
  return *std::min_element(visiting.begin(), visiting.end());
}

// A structure with its maps: the generator's witness and, if it finds one, the compiler's.
struct Subject {
  std::string name;  // e.g. "main"
  Structure structure;
  std::vector<std::pair<std::string, Map>> maps;  // source name, map
  std::string compiler_note;
};

Subject make_subject(const std::string& name, std::uint32_t size, std::uint64_t seed, Height h,
                     const std::string& compiler_name) {
  GeneratedStructure g = generate(Family::random_buildable, {size, seed, h});
  Subject subject{name, g.structure, {{"witness", *g.witness}}, {}};
  if (const Compiler* compiler = builtin_compilers().find(compiler_name)) {
    // A compiler's map that equals the witness would only repeat the same rows.
    const CompileResult result = run_compiler(*compiler, g.structure);
    if (result.map && !(*result.map == *g.witness))
      subject.maps.emplace_back(compiler_name, *result.map);
    subject.compiler_note = !result.map ? fmt::format("{} found no map", compiler_name)
                            : *result.map == *g.witness
                                ? fmt::format("{}'s map equals the witness", compiler_name)
                                : fmt::format("{}'s map differs from the witness", compiler_name);
  }
  return subject;
}

struct Optimised {
  OptimizationResult result;
  OptimizationMethod method;
  bool height_aware;
};

Optimised optimise(const TransitionGraph& graph, const Structure& structure,
                   OptimizationMethod method, bool height_aware, std::uint64_t max_iterations,
                   double time_limit_seconds = 0) {
  const VisitingObjective objective(
      graph, height_aware ? remaining_brick_demand(graph, structure) : unit_demand(graph));
  OptimizationOptions options;
  options.method = method;
  options.max_iterations = max_iterations;
  options.time_limit_seconds = time_limit_seconds;
  return {optimize_transition_probabilities(objective, uniform_transition_probabilities(graph),
                                            options),
          method, height_aware};
}

struct Variant {
  std::string name;
  TransitionProbabilities transition;
  bool replanned;  // re-optimised for the bricks still needed during construction
};

struct RunRow {
  std::string subject, source, probabilities, spacing;
  std::uint32_t run;
  std::uint64_t seed;
  SimulationResult result;
};

struct Summary {
  std::uint32_t completed = 0, deadlocks = 0, limits = 0;
  double mean = 0, wasted_mean = 0;
  std::uint64_t min = 0, max = 0;
};

Summary summarise(const std::vector<RunRow>& rows) {
  Summary s;
  std::vector<std::uint64_t> steps;
  double wasted = 0;
  for (const RunRow& r : rows) {
    if (r.result.outcome == SimulationOutcome::completed) {
      steps.push_back(r.result.steps);
      wasted += static_cast<double>(r.result.wasted_trips);
    }
    s.deadlocks += r.result.outcome == SimulationOutcome::deadlock;
    s.limits += r.result.outcome == SimulationOutcome::step_limit;
  }
  s.completed = static_cast<std::uint32_t>(steps.size());
  if (!steps.empty()) {
    s.mean = std::accumulate(steps.begin(), steps.end(), 0.0) / static_cast<double>(steps.size());
    s.wasted_mean = wasted / static_cast<double>(steps.size());
    s.min = *std::min_element(steps.begin(), steps.end());
    s.max = *std::max_element(steps.begin(), steps.end());
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  CLI::App app{"Sec. 8 experiment: uniform vs optimised transition probabilities"};
  app.add_option("--output-dir", settings.output_dir, "where CSV, maps and heatmaps go")
      ->capture_default_str();
  app.add_option("--size", settings.size)->capture_default_str();
  app.add_option("--seed", settings.seed, "generator seed of the structure")->capture_default_str();
  app.add_option("--max-height", settings.max_height, "of the main structure")
      ->capture_default_str();
  app.add_option("--tall-max-height", settings.tall_max_height,
                 "of the second structure (height-aware objective)")
      ->capture_default_str();
  app.add_option("--robots", settings.robots)->capture_default_str();
  app.add_option("--runs", settings.runs, "simulation seeds 1..runs")->capture_default_str();
  app.add_option("--compare-sizes", settings.compare_sizes,
                 "random-buildable sizes for SLSQP vs gradient")
      ->delimiter(',');
  app.add_option("--scaling-sizes", settings.scaling_sizes, "flat and random sizes, gradient only")
      ->delimiter(',');
  app.add_option("--time-limit", settings.scaling_time_limit,
                 "seconds per optimisation in the SLSQP-vs-gradient table")
      ->capture_default_str();
  app.add_option("--compiler", settings.compiler, "second map source besides the witness")
      ->capture_default_str();
  app.add_option("--replan-every", settings.replan_every,
                 "bricks between re-optimisations of the re-planned variant")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  fs::create_directories(settings.output_dir);

  // 1. SLSQP vs projected gradient on the same maps (generator witnesses), then the gradient
  //    alone where SLSQP's dense matrices are out of reach.
  std::ofstream optimizers(settings.output_dir / "optimizers.csv");
  optimizers << "family,size,seed,edges,free_variables,method,uniform_objective,objective,"
                "smallest_visit_uniform,smallest_visit,iterations,evaluations,seconds,stop\n";
  std::cout << "## SLSQP vs projected gradient (same maps)\n\n"
               "| map | edges | free vars | method | objective (uniform -> optimised) | "
               "smallest P_i | evaluations | seconds |\n|---|---|---|---|---|---|---|---|\n";
  const auto compare = [&](Family family, std::uint32_t size, Height max_height, bool with_slsqp) {
    const GeneratedStructure g = generate(family, {size, 1, max_height});
    const TransitionGraph graph(g.structure, *g.witness);
    const auto uniform = uniform_transition_probabilities(graph);
    std::vector<OptimizationMethod> methods{OptimizationMethod::projected_gradient};
    if (with_slsqp) methods.insert(methods.begin(), OptimizationMethod::slsqp);
    for (const OptimizationMethod method : methods) {
      const Optimised o =
          optimise(graph, g.structure, method, false, 20000, settings.scaling_time_limit);
      const OptimizationResult& r = o.result;
      const std::string name = family == Family::flat
                                   ? std::string("flat")
                                   : fmt::format("random-buildable-h{}", max_height);
      optimizers << fmt::format(
          "{},{},1,{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{},{},{:.4f},\"{}\"\n", name, size,
          graph.edge_count(), free_variable_count(graph), to_string(method), r.initial_objective,
          r.objective, smallest_visit(graph, uniform), smallest_visit(graph, r.transition),
          r.iterations, r.evaluations, r.seconds, r.stop_reason);
      std::cout << fmt::format(
          "| {} {}x{} | {} | {} | {} | {:.4g} -> {:.3g} | {:.2g} -> {:.3g} | "
          "{} | {:.3f} |\n",
          name, size, size, graph.edge_count(), free_variable_count(graph), to_string(method),
          r.initial_objective, r.objective, smallest_visit(graph, uniform),
          smallest_visit(graph, r.transition), r.evaluations, r.seconds);
      std::cout << std::flush;
    }
  };
  for (const std::uint32_t size : settings.compare_sizes)
    for (const Height h : {settings.max_height, settings.tall_max_height})
      compare(Family::random_buildable, size, h, true);
  for (const std::uint32_t size : settings.scaling_sizes) {
    compare(Family::flat, size, 1, false);
    compare(Family::random_buildable, size, settings.tall_max_height, false);
  }
  optimizers.close();

  // 2. The construction experiment: uniform vs optimised, on the main structure and a taller one.
  std::vector<Subject> subjects;
  subjects.push_back(
      make_subject("main", settings.size, settings.seed, settings.max_height, settings.compiler));
  subjects.push_back(make_subject("tall", settings.size, settings.seed, settings.tall_max_height,
                                  settings.compiler));
  std::ofstream simulation_csv(settings.output_dir / "simulation.csv");
  simulation_csv << "structure,map,probabilities,spacing,run,seed,outcome,steps,trips,"
                    "wasted_trips\n";
  std::cout << "\n## Construction with " << settings.robots << " robots, " << settings.runs
            << " seeds\n\n| structure | bricks | map | probabilities | spacing | completed | "
               "steps mean | min | max | wasted trips (mean) | speed-up |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Subject& subject : subjects) {
    write_file(settings.output_dir / fmt::format("structure-{}.txt", subject.name),
               format_structure(subject.structure));
    std::cerr << subject.name << ": " << subject.compiler_note << '\n';
    for (const auto& [source, map] : subject.maps) {
      const TransitionGraph graph(subject.structure, map);
      const auto uniform = uniform_transition_probabilities(graph);
      std::vector<Variant> variants{{"uniform", uniform, false}};
      for (const bool height_aware : {false, true})
        for (const OptimizationMethod method :
             {OptimizationMethod::slsqp, OptimizationMethod::projected_gradient}) {
          const Optimised o = optimise(graph, subject.structure, method, height_aware, 20000);
          const std::string name =
              fmt::format("{}{}", to_string(method), height_aware ? "-height-aware" : "");
          variants.push_back({name, o.result.transition, false});
          std::cerr << fmt::format("{} {} {}: objective {:.4g} -> {:.4g} in {:.2f} s ({})\n",
                                   subject.name, source, name, o.result.initial_objective,
                                   o.result.objective, o.result.seconds, o.result.stop_reason);
        }
      // Re-planned: start from the height-aware optimum, re-optimise for the bricks still needed
      // every `replan_every` bricks (a few gradient steps from the probabilities in use).
      const auto height_aware =
          std::find_if(variants.begin(), variants.end(),
                       [](const Variant& v) { return v.name == "slsqp-height-aware"; });
      Variant replanned{"replanned", height_aware->transition, true};
      variants.push_back(std::move(replanned));
      // Heatmaps share one colour scale per structure and map.
      double lowest = 0.1;
      for (const Variant& variant : variants)
        lowest = std::min(lowest, smallest_visit(graph, variant.transition));
      for (const auto& [name, transition, replanned] : variants) {
        Map with_probabilities = map;
        with_probabilities.clear_probabilities();
        store_transition_probabilities(graph, transition, with_probabilities);
        // The gradient variants' maps and pictures are the SLSQP ones to the eye: not written.
        const bool keep_files = name.rfind("gradient", 0) != 0 && !replanned;
        if (keep_files)
          write_file(
              settings.output_dir / fmt::format("map-{}-{}-{}.json", subject.name, source, name),
              format_map_json(subject.structure, with_probabilities));
        const VisitingObjective plain(graph, unit_demand(graph));
        const VisitingObjective per_brick(graph, remaining_brick_demand(graph, subject.structure));
        HeatmapOptions heatmap;
        heatmap.lowest = lowest;
        heatmap.title = fmt::format(
            "{} map, {} probabilities: J {:.3g}, J per brick {:.3g}, smallest P_i {:.2g}", source,
            name, plain.value(transition), per_brick.value(transition),
            smallest_visit(graph, transition));
        if (keep_files)
          write_file(
              settings.output_dir / fmt::format("heatmap-{}-{}-{}.svg", subject.name, source, name),
              render_heatmap_svg(
                  subject.structure,
                  visiting_probabilities_by_cell(graph, visiting_probabilities(graph, transition)),
                  heatmap));

        for (const SpacingRule spacing :
             {SpacingRule::yield_to_robots_ahead, SpacingRule::strict}) {
          std::vector<RunRow> rows;
          for (std::uint32_t run = 1; run <= settings.runs; ++run) {
            SimulationOptions options;
            options.robots = settings.robots;
            options.seed = run;
            options.spacing = spacing;
            if (replanned) {
              options.replan_every_bricks = settings.replan_every;
              options.replan = [&](std::span<const Height> heights, Map& planned) {
                const VisitingObjective still_needed(
                    graph, remaining_brick_demand(graph, subject.structure, heights));
                OptimizationOptions replanning;
                replanning.method = OptimizationMethod::projected_gradient;
                replanning.max_iterations = 300;
                const auto result = optimize_transition_probabilities(
                    still_needed, transition_probabilities_of(graph, planned), replanning);
                store_transition_probabilities(graph, result.transition, planned);
                return true;
              };
            }
            RunRow row{subject.name,
                       source,
                       name,
                       to_string(spacing),
                       run,
                       run,
                       simulate_construction(subject.structure, with_probabilities, options)};
            simulation_csv << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", row.subject,
                                          row.source, row.probabilities, row.spacing, row.run,
                                          row.seed, to_string(row.result.outcome), row.result.steps,
                                          row.result.trips, row.result.wasted_trips);
            rows.push_back(std::move(row));
          }
          const Summary s = summarise(rows);
          static std::map<std::string, double> uniform_mean;
          const std::string key = subject.name + source + to_string(spacing);
          if (name == "uniform") uniform_mean[key] = s.mean;
          const double speedup =
              s.mean > 0 && uniform_mean[key] > 0 ? uniform_mean[key] / s.mean : 0;
          std::cout << fmt::format(
              "| {} | {} | {} | {} | {} | {}/{} | {:.0f} | {} | {} | {:.0f} | {} |\n", subject.name,
              subject.structure.brick_count(), source, name, to_string(spacing), s.completed,
              settings.runs, s.mean, s.min, s.max, s.wasted_mean,
              speedup > 0 ? fmt::format("{:.1f}x", speedup) : "-");
          std::cout << std::flush;
        }
      }
    }
  }
  return 0;
}
