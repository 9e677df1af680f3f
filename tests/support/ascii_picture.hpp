// Test helper: a structure and a map written as one ASCII picture, in the style render_ascii
// draws them, so that test maps are readable:
//
//   1S > 1 > 1        cell rows: tokens (height + optional S/E) separated by > or < (or ? for
//   v    ^   v        an edge without direction, ! for both directions); the '=' of a steep
//   1  > 1 < 1E       arrow and ':' around one are ignored; vertical rows: one of v ^ ? ! per
//                     column ('.' where there is no edge), separated by blanks.
// Holes ('.') are allowed in cell rows; there is no arrow between a hole and its neighbours, so a
// hole and its neighbour are separated by whitespace only.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "termes/io/structure_format.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes::testing {

struct Picture {
  Structure structure;
  Map map;
};

inline std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) {
    std::string cleaned;
    for (const char ch : w)
      if (ch != ':' && ch != '=') cleaned += ch;
    if (!cleaned.empty()) words.push_back(cleaned);
  }
  return words;
}

inline bool is_horizontal_symbol(const std::string& w) {
  return w == ">" || w == "<" || w == "?" || w == "!";
}

inline Picture parse_picture(std::string_view art) {
  std::vector<std::string> lines;
  {
    std::istringstream in{std::string(art)};
    for (std::string line; std::getline(in, line);)
      if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
  }
  // Cell rows are the even lines; their tokens without the arrows form the structure text.
  std::string structure_text;
  std::vector<std::vector<std::string>> horizontal;  // per cell row: symbol after each column
  for (std::size_t k = 0; k < lines.size(); k += 2) {
    std::vector<std::string> symbols;
    for (const std::string& w : split_words(lines[k])) {
      if (is_horizontal_symbol(w)) {
        if (symbols.empty()) throw std::invalid_argument("picture: a row starts with an arrow");
        symbols.back() = w;
        continue;
      }
      structure_text += w + " ";
      symbols.push_back("");
    }
    structure_text += "\n";
    horizontal.push_back(symbols);
  }
  Picture picture{parse_structure(structure_text, "<picture>"), Map()};
  const Structure& s = picture.structure;
  picture.map = Map(s);
  const auto apply = [&](Index a, Index b, const std::string& symbol, const char* forward,
                         const char* backward) {
    if (symbol == forward)
      picture.map.set_edge(a, b);
    else if (symbol == backward)
      picture.map.set_edge(b, a);
    else if (symbol == "!")
      picture.map.set_edge(a, b), picture.map.set_edge(b, a);
    else if (symbol != "?" && symbol != ".")
      throw std::invalid_argument("picture: unexpected edge symbol '" + symbol + "'");
  };
  for (std::uint32_t r = 0; r < s.rows(); ++r) {
    for (std::uint32_t c = 0; c + 1 < s.cols(); ++c) {
      const Index a = s.index(r, c), b = s.index(r, c + 1);
      if (s.is_location(a) && s.is_location(b)) apply(a, b, horizontal[r][c], ">", "<");
    }
    if (r + 1 == s.rows()) break;
    const auto symbols = split_words(lines.at(2 * r + 1));
    if (symbols.size() != s.cols())
      throw std::invalid_argument("picture: a vertical row needs one symbol per column");
    for (std::uint32_t c = 0; c < s.cols(); ++c) {
      const Index a = s.index(r, c), b = s.index(r + 1, c);
      if (s.is_location(a) && s.is_location(b)) apply(a, b, symbols[c], "v", "^");
    }
  }
  return picture;
}

}  // namespace termes::testing
