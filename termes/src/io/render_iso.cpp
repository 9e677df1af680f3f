#include "termes/io/render_iso.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <unordered_set>

#include <fmt/format.h>

#include "termes/model/map.hpp"

namespace termes {

namespace {

Height highest_location(const Structure& s) {
  Height highest = 0;
  for (const Height h : s.heights()) highest = std::max(highest, h);
  return highest;
}

struct Rgb {
  double r, g, b;
};

Rgb level_rgb(Height level, Height highest) {
  // Blue, teal, green, yellow, orange, red: distinguishable neighbours, and light enough in the
  // middle for black letters.
  static constexpr std::array<Rgb, 6> ramp{{{59, 111, 182},
                                            {65, 166, 154},
                                            {156, 201, 90},
                                            {242, 200, 75},
                                            {224, 123, 57},
                                            {184, 67, 58}}};
  const double t = highest <= 1 ? 0.0 : double(level - 1) / double(highest - 1);
  const double position = std::clamp(t, 0.0, 1.0) * (ramp.size() - 1);
  const std::size_t low = std::min(static_cast<std::size_t>(position), ramp.size() - 2);
  const double f = position - static_cast<double>(low);
  const Rgb& a = ramp[low];
  const Rgb& b = ramp[low + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

std::string hex(const Rgb& c, double shade = 1.0) {
  const auto channel = [&](double v) { return static_cast<int>(std::lround(v * shade)); };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(c.r), channel(c.g), channel(c.b));
}

struct Point {
  double x, y;
};

// A number for an SVG attribute: one decimal, without a trailing ".0".
std::string number(double v) {
  const double rounded = std::round(v * 10) / 10;
  return rounded == std::floor(rounded) ? fmt::format("{}", static_cast<long long>(rounded))
                                        : fmt::format("{:.1f}", rounded);
}

std::string path_data(std::initializer_list<Point> points) {
  std::string d;
  for (const Point& p : points)
    d += fmt::format("{}{},{}", d.empty() ? "M" : "L", number(p.x), number(p.y));
  return d + "Z";
}

// Grid point (row, col) (a corner of cells; (r + 0.5, c + 0.5) is the middle of cell (r,c)) at
// height z bricks, on the picture.
class Projection {
 public:
  Projection(const IsoLayout& layout, double origin_x, double origin_y)
      : half_(layout.tile_width / 2.0), brick_(layout.brick_height), x0_(origin_x), y0_(origin_y) {}
  Point operator()(double row, double col, double z) const {
    return {x0_ + (col - row) * half_, y0_ + (col + row) * half_ / 2 - z * brick_};
  }

 private:
  double half_, brick_, x0_, y0_;
};

// The grid step from a cell to its neighbour in direction d.
std::array<double, 2> step_of(Direction d) {
  switch (d) {
    case Direction::north:
      return {-1, 0};
    case Direction::east:
      return {0, 1};
    case Direction::south:
      return {1, 0};
    case Direction::west:
      return {0, -1};
  }
  return {0, 0};
}

}  // namespace

IsoLayout iso_layout(const Structure& s) {
  IsoLayout layout;
  const std::uint64_t span = std::max<std::uint64_t>(2, std::uint64_t{s.rows()} + s.cols());
  // The picture is span * tile_width / 2 pixels wide: about 1000 pixels, but at most 96 pixels a
  // location, and at least 8 up to 250 cells a side (2000 pixels); a multiple of 4, so that
  // diamond corners fall on whole pixels.
  layout.tile_width =
      static_cast<int>(std::clamp<std::uint64_t>(2000 / span / 4 * 4, span <= 500 ? 8 : 4, 96));
  // Bricks a third as high as a top face is wide (TERMES bricks are flat), but the tallest column
  // no higher than the grid's diamond is tall (and at least 300 pixels).
  const Height highest = std::max<Height>(1, highest_location(s));
  const double tallest = std::max(300.0, double(span) * layout.tile_width / 4);
  layout.brick_height = std::min(0.35 * layout.tile_width, tallest / highest);
  layout.surface =
      std::max(s.rows(), s.cols()) > 40 || s.brick_count() > 20000 || layout.brick_height < 3;
  layout.arrows = layout.tile_width >= 16;
  return layout;
}

std::string iso_level_colour(Height level, Height highest) {
  return hex(level_rgb(level, highest));
}

std::string render_iso_svg(const Structure& s, const RenderOptions& options) {
  const IsoLayout layout = iso_layout(s);
  const Height highest = std::max<Height>(1, highest_location(s));
  const std::unordered_set<Index> highlighted(options.highlighted.begin(),
                                              options.highlighted.end());
  constexpr int margin = 16;
  constexpr int legend_line = 18;
  const int title_height = options.title.empty() ? 0 : 26;
  const double half = layout.tile_width / 2.0;
  const double drawing_width = (double(s.rows()) + s.cols()) * half;
  const double column_top = highest * layout.brick_height;
  const double drawing_height = (double(s.rows()) + s.cols()) * half / 2 + column_top;
  const bool arrows = options.map && layout.arrows;

  std::vector<std::string> legend;
  legend.push_back(
      layout.surface
          ? fmt::format("one block per location; colour: its height, 1 (blue) to {} (red)", highest)
          : fmt::format("one block per brick; colour: its level, 1 (blue) to {} (red)", highest));
  legend.push_back("green: the start (S), red: an exit (E)");
  if (!highlighted.empty())
    legend.push_back(fmt::format("orange outline: {}", options.highlight_meaning.empty()
                                                           ? std::string("highlighted")
                                                           : options.highlight_meaning));
  if (arrows)
    legend.push_back("blue arrow: map edge; red dashed: too steep to climb");
  else if (options.map)
    legend.push_back("the map's arrows are left out: the top faces are too small at this size");

  // Text widths are not known without a font; sans-serif averages about 0.6 em a character.
  double content_width = drawing_width;
  for (std::size_t k = 0; k < legend.size(); ++k)
    content_width = std::max(content_width, (k == 0 ? 42 : 0) + 7.2 * legend[k].size());
  content_width = std::max(content_width, 8.4 * options.title.size());
  const int width = static_cast<int>(std::ceil(content_width)) + 2 * margin;
  // Room above the drawing for the pins of the start and exits.
  const double pin_radius = std::clamp(layout.tile_width / 7.0, 5.0, 11.0);
  const double pin_height = 3.5 * pin_radius;
  const double drawing_top = margin + title_height + pin_height;
  const int legend_top = static_cast<int>(std::ceil(drawing_top + drawing_height)) + 12;
  const int height = legend_top + static_cast<int>(legend.size()) * legend_line + margin;
  const Projection at(layout, margin + (width - 2 * margin - drawing_width) / 2 + s.rows() * half,
                      drawing_top + column_top);

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\" class=\"termes-iso\" data-mode=\"{2}\">\n",
      width, height, layout.surface ? "surface" : "bricks");
  // The brick: its top face in the colour of its level, the south face a little darker and the
  // east face darker still (light from the north-west). Its origin is the top face's back corner.
  const double quarter = layout.tile_width / 4.0, tall = layout.brick_height;
  out += "<defs>";
  if (!layout.surface) {
    const std::string outline =
        " stroke=\"#222\" stroke-opacity=\".45\" stroke-width=\".7\" stroke-linejoin=\"round\"";
    const std::string south_face = path_data(
        {{-half, quarter}, {0, 2 * quarter}, {0, 2 * quarter + tall}, {-half, quarter + tall}});
    const std::string east_face = path_data(
        {{0, 2 * quarter}, {half, quarter}, {half, quarter + tall}, {0, 2 * quarter + tall}});
    out += fmt::format(
        "<g id=\"brick\"><path d=\"{0}\" fill=\"currentColor\"{3}/>"
        "<path d=\"{1}\" fill=\"currentColor\"/><path d=\"{1}\" fill=\"#000\" "
        "fill-opacity=\".18\"{3}/>"
        "<path d=\"{2}\" fill=\"currentColor\"/><path d=\"{2}\" fill=\"#000\" "
        "fill-opacity=\".36\"{3}/>"
        "</g>",
        path_data({{0, 0}, {half, quarter}, {0, 2 * quarter}, {-half, quarter}}), south_face,
        east_face, outline);
  }
  out +=
      "<marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"3\" "
      "markerHeight=\"3\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#1f4e99\"/>"
      "</marker><marker id=\"steep-arrow\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" "
      "markerWidth=\"3\" markerHeight=\"3\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" "
      "fill=\"#c0392b\"/></marker></defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!options.title.empty())
    out += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"15\">{}</text>\n", margin,
                       xml_escape(options.title));
  out += fmt::format(
      "<path class=\"ground\" d=\"{}\" fill=\"#ecebe6\" stroke=\"#c9c7bf\"/>\n",
      path_data({at(0, 0, 0), at(0, s.cols(), 0), at(s.rows(), s.cols(), 0), at(s.rows(), 0, 0)}));

  const auto height_or_ground = [&](Index i, Direction d) {
    const Index n = s.neighbour(i, d);
    return n == no_index ? Height{0} : s.height(n);
  };
  const double mark_width = std::max(1.5, layout.tile_width / 14.0);
  const double arrow_width = std::max(1.2, layout.tile_width / 28.0);
  // Painter's order: back to front by row + column; cells on one such diagonal do not overlap.
  for (std::uint64_t diagonal = 0; diagonal + 1 < std::uint64_t{s.rows()} + s.cols(); ++diagonal) {
    const std::uint32_t first_row =
        diagonal < s.cols() ? 0 : static_cast<std::uint32_t>(diagonal - s.cols() + 1);
    for (std::uint32_t r = first_row; r < s.rows() && r <= diagonal; ++r) {
      const auto c = static_cast<std::uint32_t>(diagonal - r);
      const Index i = s.index(r, c);
      if (!s.is_location(i)) continue;
      const Height h = s.height(i);
      out += fmt::format("<g data-cell=\"{},{}\">", r, c);
      if (layout.surface) {
        // Only the part of a side face above the neighbour in front of it can show.
        const Rgb colour = level_rgb(h, highest);
        if (const Height south = height_or_ground(i, Direction::south); south < h)
          out += fmt::format("<path d=\"{}\" fill=\"{}\"/>",
                             path_data({at(r + 1, c, h), at(r + 1, c + 1, h),
                                        at(r + 1, c + 1, south), at(r + 1, c, south)}),
                             hex(colour, 0.8));
        if (const Height east = height_or_ground(i, Direction::east); east < h)
          out += fmt::format("<path d=\"{}\" fill=\"{}\"/>",
                             path_data({at(r + 1, c + 1, h), at(r, c + 1, h), at(r, c + 1, east),
                                        at(r + 1, c + 1, east)}),
                             hex(colour, 0.62));
        out += fmt::format(
            "<path class=\"top\" d=\"{}\" fill=\"{}\"/>",
            path_data({at(r, c, h), at(r, c + 1, h), at(r + 1, c + 1, h), at(r + 1, c, h)}),
            hex(colour));
      } else {
        for (Height level = 1; level <= h; ++level) {
          const Point corner = at(r, c, level);
          out += fmt::format("<use href=\"#brick\" x=\"{}\" y=\"{}\" color=\"{}\"/>",
                             number(corner.x), number(corner.y), iso_level_colour(level, highest));
        }
      }
      const char* outline = s.is_start(i)          ? "#1e8449"
                            : s.is_exit(i)         ? "#c0392b"
                            : highlighted.count(i) ? "#e67e22"
                                                   : nullptr;
      if (outline) {
        // Inset, so that neighbouring marks do not touch.
        out += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"/>",
                           path_data({at(r + 0.12, c + 0.12, h), at(r + 0.12, c + 0.88, h),
                                      at(r + 0.88, c + 0.88, h), at(r + 0.88, c + 0.12, h)}),
                           outline, number(mark_width));
      }
      if (arrows)
        for (const Direction d : all_directions) {
          const Index n = s.neighbour(i, d);
          if (n == no_index || !options.map->points(i, n)) continue;
          const auto [dr, dc] = step_of(d);
          const Point from = at(r + 0.5 + 0.12 * dr, c + 0.5 + 0.12 * dc, h);
          const Point to = at(r + 0.5 + 0.47 * dr, c + 0.5 + 0.47 * dc, h);
          const bool steep = !s.traversable(i, n);
          out += fmt::format(
              "<line class=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" "
              "stroke-width=\"{}\"{} marker-end=\"url(#{})\"/>",
              steep ? "steep" : "step", number(from.x), number(from.y), number(to.x), number(to.y),
              steep ? "#c0392b" : "#1f4e99", number(arrow_width),
              steep ? " stroke-dasharray=\"3,2\"" : "", steep ? "steep-arrow" : "arrow");
        }
      out += "</g>\n";
    }
  }

  // Pins over the start and the exits, drawn last: a location at the back may be hidden behind
  // taller ones, and these are what a reader looks for first.
  std::vector<Index> marked = s.exits();
  if (s.start() != no_index) marked.insert(marked.begin(), s.start());
  for (const Index i : marked) {
    const Point top = at(s.cell(i).row + 0.5, s.cell(i).col + 0.5, s.height(i));
    const double head = top.y - pin_height + pin_radius;
    const char* colour = s.is_start(i) ? "#1e8449" : "#c0392b";
    out += fmt::format(
        "<g class=\"pin\"><line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333\" "
        "stroke-width=\"1.5\"/><circle cx=\"{0}\" cy=\"{2}\" r=\"{3}\" fill=\"{4}\" "
        "stroke=\"white\"/>",
        number(top.x), number(top.y), number(head), number(pin_radius), colour);
    if (pin_radius >= 8)
      out += fmt::format(
          "<text x=\"{}\" y=\"{}\" font-size=\"{}\" font-weight=\"bold\" text-anchor=\"middle\" "
          "fill=\"white\">{}</text>",
          number(top.x), number(head + pin_radius * 0.45), number(pin_radius * 1.3),
          s.is_start(i) ? "S" : "E");
    out += "</g>\n";
  }

  out += "<g class=\"legend\" font-size=\"12\" fill=\"#444\">\n";
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const int y = legend_top + static_cast<int>(k) * legend_line;
    if (k == 0) {
      // The colour ramp, five samples from the lowest level to the highest.
      for (int sample = 0; sample < 5; ++sample)
        out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"7\" height=\"12\" fill=\"{}\"/>",
                           margin + 7 * sample, y,
                           iso_level_colour(1 + (highest - 1) * sample / 4, highest));
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", margin + (k == 0 ? 42 : 0), y + 11,
                       xml_escape(legend[k]));
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace termes
