// repair-bench: `termes repair` on generated unbuildable structures (docs/results.md, "Repair").
// For each family, size and seed it generates a structure, keeps it if exact finds it
// unbuildable (terrain is buildable or not by chance; random-unbuildable always is), repairs it
// and writes one CSV row: the number of changes needed and the time, the check by exact
// included. --search linear compares the two searches; with --no-face-switches the implied face switch bounds are left out, to measure
// what they bring.
#include <chrono>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bfd/registry.hpp"
#include "termes/generators/generators.hpp"
#include "termes/repair/repair.hpp"

using namespace termes;

int main(int argc, char** argv) {
  CLI::App app{"repair-bench: termes repair on unbuildable generated structures", "repair-bench"};
  std::string family_name = "terrain";
  std::vector<std::uint32_t> sizes{10, 20, 30};
  std::uint32_t seeds = 10;
  double holes = 0.05;
  double time_limit = 60;
  bool no_face_switches = false;
  std::string search = "core-guided";
  std::string csv_path;
  app.add_option("--family", family_name, "terrain or random-unbuildable")
      ->check(CLI::IsMember({"terrain", "random-unbuildable"}))
      ->capture_default_str();
  app.add_option("--sizes", sizes, "grid sizes n (n x n), comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--seeds", seeds, "seeds 1..K tried per size")->capture_default_str();
  app.add_option("--holes", holes, "terrain: fraction of holes and cliffs")->capture_default_str();
  app.add_option("--time-limit", time_limit, "seconds per repair")->capture_default_str();
  app.add_option("--search", search, "core-guided or linear (RepairOptions::search)")
      ->check(CLI::IsMember({"core-guided", "linear"}))
      ->capture_default_str();
  app.add_flag("--no-face-switches", no_face_switches, "leave out the implied face switch bounds");
  app.add_option("--csv", csv_path, "write the rows here too");
  CLI11_PARSE(app, argc, argv);

  const Family family = *family_from_string(family_name);
  const Compiler& exact = *builtin_compilers().find("exact");
  std::ofstream csv;
  if (!csv_path.empty()) csv.open(csv_path);
  const std::string header =
      "family,size,holes,seed,locations,status,changes,seconds,conflicts,solve_calls,"
      "face_switches,search";
  std::cout << header << '\n';
  if (csv) csv << header << '\n';
  for (const std::uint32_t size : sizes)
    for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
      GeneratorOptions g;
      g.size = size;
      g.seed = seed;
      g.holes = holes;
      const Structure s = generate(family, g).structure;
      CompileOptions quick;
      quick.time_limit_seconds = time_limit;
      quick.parameters.emplace("explain-seconds", "0");
      if (run_compiler(exact, s, quick).status != CompileStatus::unbuildable) continue;
      RepairOptions options;
      options.limits.time_limit_seconds = time_limit;
      options.face_switches = !no_face_switches;
      options.search = search == "linear" ? RepairSearch::linear : RepairSearch::core_guided;
      const auto begin = std::chrono::steady_clock::now();
      const RepairResult r = repair_structure(s, options, exact);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
      double conflicts = 0, solve_calls = 0;
      for (const auto& [key, value] : r.statistics.extra) {
        if (key == "conflicts") conflicts = value;
        if (key == "solve_calls") solve_calls = value;
      }
      const std::string row = fmt::format(
          "{},{},{},{},{},{},{},{:.3f},{},{},{},{}", family_name, size,
          family == Family::terrain ? holes : 0.0, seed, s.location_count(), to_string(r.status),
          r.status == RepairStatus::repaired ? std::to_string(r.changes.size()) : "", seconds,
          conflicts, solve_calls, no_face_switches ? "off" : "on", search);
      std::cout << row << std::endl;
      if (csv) csv << row << '\n' << std::flush;
    }
  return 0;
}
