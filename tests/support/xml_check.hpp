// Test helper: whether a document is well-formed XML as far as the project's SVG writers go:
// every element closed in order, attribute values quoted, no raw '<' or '&' in text. Not a
// full XML parser (no DTDs, CDATA or processing instructions, which the writers never emit).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace termes::testing {

// Empty if well-formed, otherwise what is wrong and at which byte.
inline std::string xml_problem(std::string_view text) {
  std::vector<std::string_view> open;
  std::size_t at = 0;
  const auto fail = [&](const std::string& what) {
    return what + " at byte " + std::to_string(at);
  };
  while (at < text.size()) {
    if (text[at] == '&') {
      const std::size_t end = text.find(';', at);
      if (end == std::string_view::npos || end - at > 8) return fail("a raw '&'");
      at = end + 1;
      continue;
    }
    if (text[at] != '<') {
      ++at;
      continue;
    }
    std::size_t end = at + 1;
    char quote = 0;
    for (; end < text.size() && (quote || text[end] != '>'); ++end)
      if (text[end] == '"' || text[end] == '\'')
        quote = quote == text[end] ? 0 : quote ? quote : text[end];
      else if (!quote && text[end] == '<')
        return fail("a '<' inside a tag");
    if (end >= text.size()) return fail("an unclosed tag");
    const std::string_view tag = text.substr(at + 1, end - at - 1);
    const bool closing = !tag.empty() && tag.front() == '/';
    const bool empty = !tag.empty() && tag.back() == '/';
    const std::string_view body = tag.substr(closing ? 1 : 0);
    const std::string_view name = body.substr(0, body.find_first_of(" \t\n/"));
    if (name.empty()) return fail("a tag without a name");
    if (closing) {
      if (open.empty() || open.back() != name)
        return fail(std::string(name) + ": closing tag without its opening tag");
      open.pop_back();
    } else if (!empty) {
      open.push_back(name);
    }
    at = end + 1;
  }
  if (!open.empty()) return std::string(open.back()) + ": an element that is never closed";
  return {};
}

}  // namespace termes::testing
