// Isometric 3-D pictures of structures, in the style of Fig. 1.A of the paper: every location a
// column of stacked bricks, seen from above the north-west corner (rows run down to the left,
// columns down to the right). Hidden faces are handled by drawing order (painter's algorithm):
// columns from the back (row + column small) to the front, each from its bottom brick up, so that
// whatever is drawn later is nearer the viewer. The replay page of `termes simulate --replay`
// (termes/construction/replay.hpp) draws with the same layout and colours.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "termes/io/render.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// How large a structure is drawn. Chosen from the grid alone, so that a picture stays about
// 1000 pixels wide and readable from 5 x 5 (large bricks, letters on the start and exits) to
// 100 x 100 (a height-coloured surface).
struct IsoLayout {
  // One coloured block per location instead of individual bricks: beyond 40 cells a side,
  // 20,000 bricks, or bricks thinner than 3 pixels, outlines of single bricks are only noise.
  bool surface = false;
  int tile_width = 0;       // pixels: width of a location's top face (a diamond half as tall)
  double brick_height = 0;  // pixels: how much one brick raises a column
  // The map's arrows are drawn only where a top face is wide enough to show them (16 pixels,
  // up to about 60 x 60); `termes render` says when it leaves them out.
  bool arrows = false;
};
IsoLayout iso_layout(const Structure& structure);

// The colour of a brick at `level` (1 = on the ground) in a structure whose highest location has
// `highest` bricks: a ramp from blue (low) through green and yellow to red (high), "#rrggbb".
std::string iso_level_colour(Height level, Height highest);

// A standalone SVG document: the ground, the columns (in brick mode one <use> of the brick
// symbol per brick; in surface mode one top face per location and the side faces that show),
// each location's drawing in a <g data-cell="row,col">, start (S, green) and exits (E, red)
// marked on their top faces, the map's arrows on the top faces if options.map is set and they
// fit, and a legend below. options.highlighted locations get an orange outline; options.title
// is written above the drawing.
std::string render_iso_svg(const Structure& structure, const RenderOptions& options = {});

}  // namespace termes
