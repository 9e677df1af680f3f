// Pictures of structures and maps: ASCII in the style of Fig. 1.B of the paper (heights as digits,
// arrows between cells, S and E marked) and SVG (heights as shades, arrows, steep edges dashed).
#pragma once

#include <string>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

struct RenderOptions {
  const Map* map = nullptr;        // draw this map's arrows (none: the structure alone)
  std::vector<Index> highlighted;  // cells to mark, e.g. where a compiler got stuck
  std::string highlight_meaning;   // what the marks mean, for the SVG legend ("highlighted")
  std::string title;               // SVG title / first ASCII line, if not empty
};

// ASCII: each cell is its height followed by S (start), E (exit), * (highlighted) or a blank.
// Between neighbours: > < v ^ give the map's direction; an edge too steep to traverse (heights
// differ by more than one) is drawn => or <= across, :v: or :^: down; '?' marks an edge without
// direction, '!' one given both ways. Without a map, steep edges are drawn as walls ('|', '---').
std::string render_ascii(const Structure& structure, const RenderOptions& options = {});

// A standalone SVG document, with a legend below the grid that names every colour the drawing
// uses (and is as wide as it needs, however narrow the structure).
std::string render_svg(const Structure& structure, const RenderOptions& options = {});

// Text made safe for XML/SVG: & < > " escaped.
std::string xml_escape(const std::string& text);

}  // namespace termes
