// The structure text format of docs/formats.md, "Structures": one grid row per line, tokens are
// heights (optionally followed by S or E), '.' or '0' for "no location".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "termes/model/structure.hpp"

namespace termes {

// Limits and notes of reading a structure.
struct StructureReadOptions {
  // Grids of more cells (rows x columns, after padding short rows) are refused with an
  // InputError naming the size, before the grid is allocated. A file of 80 KB with one long row
  // would otherwise pad to hundreds of millions of cells.
  std::uint64_t max_cells = 0xFFFFFFFFull;
  // If given, receives one line per row shorter than the longest ("FILE:LINE: row R has K of N
  // columns; padded with holes"), at most 10, then a count of the rest.
  std::vector<std::string>* warnings = nullptr;
};

// Parses a structure. `file_name` is used in error messages only.
// Throws InputError ("FILE:LINE:COL: what was expected") on any malformed input; a token shown in
// a message is cut to 40 characters and its control bytes escaped (printable_excerpt).
Structure parse_structure(std::string_view text, const std::string& file_name,
                          const StructureReadOptions& options = {});

// Reads and parses a structure file ("-" is standard input).
Structure read_structure_file(const std::string& path, const StructureReadOptions& options = {});

// Writes a structure in the text format, columns aligned; parse_structure reads it back equal.
std::string format_structure(const Structure& structure);

}  // namespace termes
