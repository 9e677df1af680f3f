// Reading the STRUCTURE and MAP.json arguments that `termes optimize` and `termes simulate`
// share: both files parsed, the structure well formed, the map of the same structure.
#pragma once

#include <string>

#include "command.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/structure.hpp"

namespace termes::cli {

struct StructureAndMap {
  Structure structure;
  MapFile map_file;
};

// Throws InputError (FILE:LINE:COL) for anything malformed.
inline StructureAndMap read_structure_and_map(const std::string& structure_path,
                                              const std::string& map_path,
                                              const StructureInputOptions& options = {}) {
  StructureAndMap input{read_structure(structure_path, options, /*quiet=*/false), {}};
  if (const std::string problem = structure_problem(input.structure); !problem.empty())
    throw InputError(structure_path, 1, 1, problem);
  input.map_file = read_map_file(map_path);
  require_same_structure(input.map_file, input.structure, map_path);
  return input;
}

}  // namespace termes::cli
