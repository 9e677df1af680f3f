#include "termes/construction/probability_heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/io/render.hpp"

namespace termes {

namespace {

constexpr int cell_px = 40;
constexpr int margin_px = 20;
constexpr int title_px = 28;
constexpr int bar_width_px = 18;
constexpr int bar_gap_px = 24;
constexpr int bar_labels_px = 56;

struct Rgb {
  double r, g, b;
};

// An ordered scale from dark blue (rarely visited) through teal and green to yellow (always
// visited), monotone in lightness so that it also reads in grey.
Rgb colour_at(double t) {
  static constexpr std::array<Rgb, 5> anchors{
      {{24, 28, 92}, {38, 96, 150}, {32, 150, 140}, {124, 196, 90}, {246, 230, 72}}};
  t = std::clamp(t, 0.0, 1.0) * (anchors.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(t), anchors.size() - 2);
  const double f = t - static_cast<double>(k);
  const Rgb& a = anchors[k];
  const Rgb& b = anchors[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::string hex(const Rgb& c) {
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0)));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

bool is_light(const Rgb& c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b > 140; }

// Two significant digits, short: 1, 0.25, 0.031, 4.2e-05.
std::string short_value(double v) {
  if (v >= 0.995) return "1";
  if (v >= 0.001) return fmt::format("{:.2g}", v);
  if (v <= 0) return "0";
  return fmt::format("{:.1e}", v);
}

}  // namespace

std::string render_heatmap_svg(const Structure& structure, std::span<const double> values_by_cell,
                               const HeatmapOptions& options) {
  if (values_by_cell.size() != structure.cell_count())
    throw std::invalid_argument(fmt::format("expected {} values (one per cell), got {}",
                                            structure.cell_count(), values_by_cell.size()));
  double lowest = options.lowest;
  if (!(lowest > 0)) {
    lowest = 1.0;
    for (Index i = 0; i < structure.cell_count(); ++i)
      if (structure.is_location(i) && values_by_cell[i] > 0)
        lowest = std::min(lowest, values_by_cell[i]);
    // At least one decade, so that a structure visited everywhere still has a scale.
    lowest = std::min(lowest, 0.1);
  }
  const double decades = -std::log10(lowest);
  const auto scale = [&](double v) { return v > 0 ? 1.0 + std::log10(v) / decades : 0.0; };

  const int top = margin_px + (options.title.empty() ? 0 : title_px);
  const int grid_w = static_cast<int>(structure.cols()) * cell_px;
  const int grid_h = static_cast<int>(structure.rows()) * cell_px;
  const int bar_x = margin_px + grid_w + bar_gap_px;
  // About 8 px per character of the 15 px title font.
  const int title_w = 2 * margin_px + static_cast<int>(options.title.size()) * 8;
  const int width = std::max(bar_x + bar_width_px + bar_labels_px + margin_px, title_w);
  const int height = top + std::max(grid_h, 160) + margin_px + 14;

  std::string svg;
  auto out = std::back_inserter(svg);
  fmt::format_to(out,
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
                 "viewBox=\"0 0 {} {}\" font-family=\"sans-serif\">\n"
                 "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
                 width, height, width, height);
  if (!options.title.empty())
    fmt::format_to(out, "<text x=\"{}\" y=\"{}\" font-size=\"15\">{}</text>\n", margin_px,
                   margin_px + 16, xml_escape(options.title));
  for (Index i = 0; i < structure.cell_count(); ++i) {
    const Cell c = structure.cell(i);
    const int x = margin_px + static_cast<int>(c.col) * cell_px;
    const int y = top + static_cast<int>(c.row) * cell_px;
    if (!structure.is_location(i)) {
      fmt::format_to(out,
                     "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f4f4f4\" "
                     "stroke=\"#dddddd\"/>\n",
                     x, y, cell_px, cell_px);
      continue;
    }
    const double v = values_by_cell[i];
    const Rgb colour = v > 0 ? colour_at(scale(v)) : Rgb{0, 0, 0};
    const char* ink = is_light(colour) ? "black" : "white";
    fmt::format_to(out,
                   "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
                   "stroke=\"white\"><title>{} P = {:.6g}</title></rect>\n"
                   "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\" "
                   "fill=\"{}\">{}</text>\n",
                   x, y, cell_px, cell_px, hex(colour), format_cell(c), v, x + cell_px / 2,
                   y + cell_px / 2 + 8, ink, short_value(v));
    const char* role = structure.is_start(i) ? "S" : structure.is_exit(i) ? "E" : "";
    const std::string label = fmt::format("{}{}", role, structure.height(i));
    fmt::format_to(out, "<text x=\"{}\" y=\"{}\" font-size=\"9\" fill=\"{}\">{}</text>\n", x + 3,
                   y + 11, ink, label);
  }
  // The colour bar: one band per 1/64 of the scale, a tick per decade.
  const int bar_h = std::max(grid_h, 160);
  constexpr int bands = 64;
  for (int k = 0; k < bands; ++k) {
    const double t = 1.0 - (k + 0.5) / bands;
    fmt::format_to(out,
                   "<rect x=\"{}\" y=\"{:.2f}\" width=\"{}\" height=\"{:.2f}\" fill=\"{}\"/>\n",
                   bar_x, top + k * bar_h / static_cast<double>(bands), bar_width_px,
                   bar_h / static_cast<double>(bands) + 0.5, hex(colour_at(t)));
  }
  for (int decade = 0; decade <= static_cast<int>(std::floor(decades + 1e-9)); ++decade) {
    const double y = top + bar_h * (decade / decades);
    fmt::format_to(out,
                   "<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"black\"/>\n"
                   "<text x=\"{}\" y=\"{:.1f}\" font-size=\"11\">{}</text>\n",
                   bar_x + bar_width_px, y, bar_x + bar_width_px + 4, y, bar_x + bar_width_px + 7,
                   y + 4, decade == 0 ? std::string("1") : fmt::format("1e-{}", decade));
  }
  fmt::format_to(out, "<text x=\"{}\" y=\"{}\" font-size=\"11\">P_i</text>\n", bar_x,
                 top + bar_h + 14);
  svg += "</svg>\n";
  return svg;
}

}  // namespace termes
