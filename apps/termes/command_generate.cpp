// `termes generate FAMILY --size N [--seed S] [--max-height H] [--exits K] [--start corner|border|random]`:
// a structure on standard output.
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "front_end.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"

namespace termes::cli {

namespace {
struct GenerateCommand {
  std::string family;
  std::uint32_t size = 0;
  std::uint64_t seed = 1;
  Height max_height = 7;
  double holes = 0.05;
  std::uint32_t exits = 1;
  std::string start = "corner";
  std::optional<std::uint32_t> bridges;
  std::string output;
  std::string witness_output;
};
}  // namespace

ExitStatus run_generate(const GenerateCommand& command) {
  const Family family = *family_from_string(command.family);
  GeneratorOptions options;
  options.size = command.size;
  options.seed = command.seed;
  options.max_height = command.max_height;
  options.holes = command.holes;
  options.exits = command.exits;
  options.start = *start_placement_from_string(command.start);
  options.bridges = command.bridges;
  const GeneratedStructure generated = generate(family, options);
  std::string text = "# " + std::string(to_string(family)) + " size " +
                     std::to_string(command.size) + " seed " + std::to_string(command.seed);
  if (family == Family::terrain || family == Family::castle)
    text += fmt::format(" max-height {} holes {} exits {}", command.max_height, command.holes,
                        command.exits);
  else if (command.exits != 1)
    text += fmt::format(" exits {}", command.exits);
  if (options.start != StartPlacement::corner) text += " start " + command.start;
  if (command.bridges) text += fmt::format(" bridges {}", *command.bridges);
  text += "\n";
  if (!generated.unbuildable_reason.empty())
    text += "# unbuildable: " + generated.unbuildable_reason + "\n";
  text += format_structure(generated.structure);
  write_output(command.output, text);
  if (!command.witness_output.empty()) {
    if (!generated.witness)
      throw std::invalid_argument(
          "--witness: the family " + command.family +
          (family == Family::terrain || family == Family::castle
               ? " comes without a map (compile it to find one, if one exists)"
               : " is unbuildable and has no map"));
    write_output(command.witness_output, format_map_json(generated.structure, *generated.witness,
                                                         {{"generator", command.family}}));
  }
  return ExitStatus::ok;
}

Command add_generate_command(CLI::App& parent) {
  auto options = std::make_shared<GenerateCommand>();
  CLI::App* app = parent.add_subcommand("generate",
                                        "Write a structure of one of the families of the paper's "
                                        "Fig. 4, terrain with holes and cliffs, or a castle with "
                                        "a moat");
  std::vector<std::string> names;
  for (const Family f : all_families) names.emplace_back(to_string(f));
  app->add_option("FAMILY", options->family, "family")->required()->check(CLI::IsMember(names));
  app->add_option("--size", options->size, "side n of the n x n grid")
      ->required()
      ->check(front_end::whole_number(1, 65535));
  app->add_option("--seed", options->seed, "seed of the random families")
      ->check(front_end::whole_number(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app->add_option("--max-height", options->max_height, "highest height of the random families")
      ->check(front_end::whole_number(1, max_height))
      ->capture_default_str();
  app->add_option("--holes", options->holes,
                  "terrain: fraction of locations made holes or moved to make cliffs (0..0.5)")
      ->capture_default_str();
  app->add_option("--exits", options->exits,
                  "number of exits, where exits can be: corners of the full squares (flat, "
                  "random-buildable, random-unbuildable), the corners the rafts reach, the border "
                  "(terrain, castle)")
      ->capture_default_str();
  app->add_option("--start", options->start,
                  "where the start goes: a corner (as in Fig. 4), a random border cell, or a "
                  "random location (rafts: on the ground)")
      ->check(CLI::IsMember({"corner", "border", "random"}))
      ->capture_default_str();
  app->add_option("--bridges", options->bridges,
                  "castle: bridges across the moat (0..3; default: 1..3 drawn from the seed)")
      ->check(front_end::whole_number(0, 3));
  app->add_option("--output", options->output, "write the structure here instead of stdout");
  app->add_option("--witness", options->witness_output,
                  "buildable families: also write the map that proves it (JSON) to this file");
  return {app, [options] { return run_generate(*options); }};
}

}  // namespace termes::cli
