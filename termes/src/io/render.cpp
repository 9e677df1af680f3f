#include "termes/io/render.hpp"

#include <algorithm>
#include <unordered_set>

#include <fmt/format.h>

namespace termes {

namespace {

// The symbol between two neighbours: the map's direction, or a placeholder.
char edge_symbol(const Map& map, Index from_west_or_north, Index to, char forward, char backward) {
  if (map.points(from_west_or_north, to)) return forward;
  if (map.points(to, from_west_or_north)) return backward;
  return map.is_conflicting(from_west_or_north, to) ? '!' : '?';
}

std::unordered_set<Index> as_set(const std::vector<Index>& cells) {
  return {cells.begin(), cells.end()};
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string render_ascii(const Structure& s, const RenderOptions& options) {
  const auto highlighted = as_set(options.highlighted);
  std::size_t digits = 1;
  for (const Height h : s.heights()) digits = std::max(digits, fmt::formatted_size("{}", h));
  const std::size_t cell_width = digits + 1;  // the height, then its marker
  const std::size_t pitch = cell_width + 3;   // a cell and the gap to its east neighbour
  const std::size_t line_width = s.cols() == 0 ? 0 : (s.cols() - 1) * pitch + cell_width;
  const auto marker = [&](Index i) {
    if (s.is_start(i)) return 'S';
    if (s.is_exit(i)) return 'E';
    return highlighted.count(i) ? '*' : ' ';
  };
  const auto trim = [](std::string line) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line + '\n';
  };

  std::string out;
  if (!options.title.empty()) out += options.title + '\n';
  for (std::uint32_t r = 0; r < s.rows(); ++r) {
    std::string line(line_width, ' ');
    for (std::uint32_t c = 0; c < s.cols(); ++c) {
      const Index i = s.index(r, c);
      const std::size_t x = c * pitch;
      const std::string h = s.is_location(i) ? fmt::format("{}", s.height(i)) : ".";
      line.replace(x + digits - h.size(), h.size(), h);
      line[x + digits] = s.is_location(i) ? marker(i) : ' ';
      const Index e = s.neighbour(i, Direction::east);
      if (!s.is_location(i) || e == no_index) continue;
      const bool steep = !s.traversable(i, e);
      if (options.map) {
        const char arrow = edge_symbol(*options.map, i, e, '>', '<');
        // A steep edge becomes a fat arrow, "=>" or "<=", always followed by a blank.
        line[x + cell_width + 1] = arrow;
        if (steep) {
          line[x + cell_width] = arrow == '<' ? '<' : '=';
          line[x + cell_width + 1] = arrow == '<' ? '=' : arrow;
        }
      } else if (steep) {
        line[x + cell_width + 1] = '|';
      }
    }
    out += trim(line);
    if (r + 1 == s.rows()) break;
    std::string between(line_width, ' ');
    for (std::uint32_t c = 0; c < s.cols(); ++c) {
      const Index i = s.index(r, c);
      const Index so = s.is_location(i) ? s.neighbour(i, Direction::south) : no_index;
      if (so == no_index) continue;
      const std::size_t x = c * pitch + digits - 1;  // under the last digit
      const bool steep = !s.traversable(i, so);
      if (options.map) {
        between[x] = edge_symbol(*options.map, i, so, 'v', '^');
        if (steep) between[x - 1 + (x == 0)] = between[x + 1] = ':';
      } else if (steep) {
        for (std::size_t k = x == 0 ? 0 : x - 1; k <= x + 1; ++k) between[k] = '-';
      }
    }
    out += trim(between);
  }
  return out;
}

namespace {

// One line of the SVG legend: a sample of how something is drawn, and what it means.
struct LegendEntry {
  std::string sample;  // SVG drawn in a 16 x 12 box at the origin
  std::string label;
};

// Text widths are not known without a font; sans-serif averages about 0.6 em per character.
int text_width(std::string_view text, int font_size) {
  return static_cast<int>(static_cast<double>(text.size()) * font_size * 0.6) + 1;
}

std::string cell_sample(const char* fill, const char* stroke, int stroke_width) {
  return fmt::format(
      "<rect x=\"2\" y=\"0\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"{}\" "
      "stroke-width=\"{}\"/>",
      fill, stroke, stroke_width);
}

std::string line_sample(const char* stroke, double width, const char* dashes, const char* marker) {
  return fmt::format(
      "<line x1=\"0\" y1=\"6\" x2=\"15\" y2=\"6\" stroke=\"{}\" stroke-width=\"{}\"{}{}/>", stroke,
      width, *dashes ? fmt::format(" stroke-dasharray=\"{}\"", dashes) : "",
      *marker ? fmt::format(" marker-end=\"url(#{})\"", marker) : "");
}

}  // namespace

std::string render_svg(const Structure& s, const RenderOptions& options) {
  const auto highlighted = as_set(options.highlighted);
  constexpr int cell = 36;
  constexpr int margin = 12;
  constexpr int legend_line = 16;
  Height lowest = ~Height{0}, highest = 0;
  for (const Height h : s.heights())
    if (h != 0) lowest = std::min(lowest, h), highest = std::max(highest, h);
  const auto grey_of = [&](Height h) {  // low locations light, high ones dark
    const double t = highest == lowest ? 0.3 : double(h - lowest) / (highest - lowest);
    return static_cast<int>(235 - t * 165);
  };

  // What the drawing uses, so that the legend names every colour in it and nothing else.
  bool any_steep = false, any_undirected = false, any_directed = false;
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    any_steep |= !s.traversable(a, b);
    if (options.map) {
      const bool directed = options.map->is_directed(a, b);
      any_directed |= directed;
      any_undirected |= !directed;
    }
  });
  std::vector<LegendEntry> legend;
  legend.push_back({cell_sample("rgb(200,200,200)", "#1e8449", 3), "S: the start"});
  legend.push_back({cell_sample("rgb(200,200,200)", "#c0392b", 3), "E: an exit"});
  if (!highlighted.empty())
    legend.push_back({cell_sample("rgb(200,200,200)", "#e67e22", 3),
                      options.highlight_meaning.empty() ? std::string("highlighted")
                                                        : options.highlight_meaning});
  if (lowest <= highest) {
    const int light = grey_of(lowest), dark = grey_of(highest);
    legend.push_back(
        {fmt::format("<rect x=\"0\" y=\"0\" width=\"8\" height=\"12\" fill=\"rgb({0},{0},{0})\"/>"
                     "<rect x=\"8\" y=\"0\" width=\"8\" height=\"12\" fill=\"rgb({1},{1},{1})\"/>",
                     light, dark),
         lowest == highest ? fmt::format("grey: height {} (the number in each cell)", lowest)
                           : fmt::format("light to dark grey: height {} to {} (the number in "
                                         "each cell)",
                                         lowest, highest)});
  }
  if (options.map) {
    if (any_directed) legend.push_back({line_sample("#1f4e99", 2, "", "arrow"), "map edge"});
    if (any_steep && any_directed)
      legend.push_back({line_sample("#c0392b", 1.2, "3,2", "steep-arrow"),
                        "map edge too steep to climb (height difference 2 or more)"});
    if (any_undirected)
      legend.push_back({line_sample("#e67e22", 2, "", ""),
                        "edge without exactly one direction (map not valid)"});
  } else if (any_steep) {
    legend.push_back({line_sample("#c0392b", 3, "", ""),
                      "wall: too steep to climb (height difference 2 or more)"});
  }

  const int title_height = options.title.empty() ? 0 : 24;
  const int grid_width = static_cast<int>(s.cols()) * cell;
  int content_width = std::max(grid_width, text_width(options.title, 14));
  for (const LegendEntry& entry : legend)
    content_width = std::max(content_width, 22 + text_width(entry.label, 11));
  const int width = content_width + 2 * margin;
  const int legend_top = margin + title_height + static_cast<int>(s.rows()) * cell + 8;
  const int height = legend_top + static_cast<int>(legend.size()) * legend_line + margin;

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\">\n"
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"5\" "
      "markerHeight=\"5\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#1f4e99\"/>"
      "</marker><marker id=\"steep-arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" "
      "markerWidth=\"5\" markerHeight=\"5\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" "
      "fill=\"#c0392b\"/></marker></defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height);
  if (!options.title.empty())
    out += fmt::format("<text x=\"{}\" y=\"18\" font-size=\"14\">{}</text>\n", margin,
                       xml_escape(options.title));
  const int top = margin + title_height;
  const auto x_of = [&](Index i) { return margin + static_cast<int>(s.cell(i).col) * cell; };
  const auto y_of = [&](Index i) { return top + static_cast<int>(s.cell(i).row) * cell; };

  for (Index i = 0; i < s.cell_count(); ++i) {
    if (!s.is_location(i)) continue;
    const int grey = grey_of(s.height(i));
    const char* stroke = s.is_start(i)          ? "#1e8449"
                         : s.is_exit(i)         ? "#c0392b"
                         : highlighted.count(i) ? "#e67e22"
                                                : "#888888";
    const int stroke_width = (s.is_start(i) || s.is_exit(i) || highlighted.count(i)) ? 3 : 1;
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"rgb({},{},{})\" stroke=\"{}\" "
        "stroke-width=\"{}\"/>\n",
        x_of(i) + 1, y_of(i) + 1, cell - 2, cell - 2, grey, grey, grey, stroke, stroke_width);
    const char* role = s.is_start(i) ? "S" : s.is_exit(i) ? "E" : "";
    out += fmt::format(
        "<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\" fill=\"{}\">{}{}</text>\n",
        x_of(i) + cell / 2, y_of(i) + cell / 2 + 4, grey < 130 ? "white" : "black", s.height(i),
        role);
  }
  for_each_adjacent_pair(s, [&](Index a, Index b) {
    const bool steep = !s.traversable(a, b);
    const bool horizontal = b == a + 1 && s.cell(a).row == s.cell(b).row;
    if (!options.map) {
      if (!steep) return;
      // A wall on the shared side of the two cells.
      const int x1 = horizontal ? x_of(b) : x_of(a), y1 = horizontal ? y_of(a) : y_of(b);
      out += fmt::format(
          "<line class=\"wall\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#c0392b\" "
          "stroke-width=\"3\"/>\n",
          x1, y1, horizontal ? x1 : x1 + cell, horizontal ? y1 + cell : y1);
      return;
    }
    Index from = a, to = b;
    if (options.map->points(b, a)) std::swap(from, to);
    const bool directed = options.map->is_directed(a, b);
    const int fx = x_of(from) + cell / 2, fy = y_of(from) + cell / 2;
    const int tx = x_of(to) + cell / 2, ty = y_of(to) + cell / 2;
    // Arrows span the middle of the gap between the two cell centres.
    const int x1 = fx + (tx - fx) * 3 / 10, y1 = fy + (ty - fy) * 3 / 10;
    const int x2 = fx + (tx - fx) * 7 / 10, y2 = fy + (ty - fy) * 7 / 10;
    if (!directed) {
      out += fmt::format(
          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#e67e22\" stroke-width=\"2\"/>\n",
          x1, y1, x2, y2);
      return;
    }
    out += fmt::format(
        "<line class=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" "
        "stroke-width=\"{}\"{} marker-end=\"url(#{})\"/>\n",
        steep ? "steep" : "step", x1, y1, x2, y2, steep ? "#c0392b" : "#1f4e99",
        steep ? "1.2" : "2", steep ? " stroke-dasharray=\"3,2\"" : "",
        steep ? "steep-arrow" : "arrow");
  });
  out += "<g class=\"legend\" font-size=\"11\" fill=\"#444\">\n";
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const int y = legend_top + static_cast<int>(k) * legend_line;
    out +=
        fmt::format("<g transform=\"translate({},{})\">{}</g><text x=\"{}\" y=\"{}\">{}</text>\n",
                    margin, y, legend[k].sample, margin + 22, y + 10, xml_escape(legend[k].label));
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace termes
