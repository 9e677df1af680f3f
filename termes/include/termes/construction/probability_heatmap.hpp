// Heatmaps of visiting probabilities P_i (Sec. 8, like Fig. 5 C-D of the paper): one coloured
// square per location on a logarithmic scale, with the value printed in it and a colour bar.
#pragma once

#include <span>
#include <string>

#include "termes/model/structure.hpp"

namespace termes {

struct HeatmapOptions {
  std::string title;  // first line of the picture, if not empty
  // The value at the bottom of the colour scale (the top is 1). 0: the smallest positive value
  // shown. Give two pictures the same bound to compare them.
  double lowest = 0;
};

// A standalone SVG document. `values_by_cell` has one entry per grid cell (e.g. from
// visiting_probabilities_by_cell); values of cells that are not locations are ignored.
std::string render_heatmap_svg(const Structure& structure, std::span<const double> values_by_cell,
                               const HeatmapOptions& options = {});

}  // namespace termes
