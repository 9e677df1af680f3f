// Test helper: how often a piece of text occurs in a document (an SVG, a page), overlaps
// included.
#pragma once

#include <cstddef>
#include <string>

namespace termes::testing {

inline std::size_t count_occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace termes::testing
