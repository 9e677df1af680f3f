// The map JSON format `termes-map/1` of docs/formats.md, "Maps", read and written in a streaming
// way so that maps of 16 million locations (about 0.7 GB of JSON) need no document tree.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// A map file: the structure it describes (its heights, start and exits) and the map itself.
struct MapFile {
  Structure structure;
  Map map;
};

// Parses a map file. Every edge must join two 4-adjacent locations of the described structure.
// An edge given in both directions is kept as "conflicting" (the validator reports it under
// property 0); the same direction given twice is accepted. Throws InputError with FILE:LINE:COL.
MapFile parse_map_json(std::string_view text, const std::string& file_name);
MapFile read_map_file(const std::string& path);

// Throws InputError (naming `map_file_name`) unless the map file describes exactly `expected`
// (same grid size, heights, start and exits).
void require_same_structure(const MapFile& map_file, const Structure& expected,
                            const std::string& map_file_name);

// Writes `termes-map/1`: every directed edge (both directions for a conflicting one),
// probabilities if the map has them, then the fields of `extra` (an object; e.g. compiler name
// and statistics) which readers ignore. The callers that pass `extra` include
// <nlohmann/json.hpp>; the others need only this header.
void write_map_json(std::ostream& out, const Structure& structure, const Map& map);
void write_map_json(std::ostream& out, const Structure& structure, const Map& map,
                    const nlohmann::json& extra);
std::string format_map_json(const Structure& structure, const Map& map);
std::string format_map_json(const Structure& structure, const Map& map,
                            const nlohmann::json& extra);

}  // namespace termes
