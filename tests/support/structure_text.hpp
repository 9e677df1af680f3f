// Test helper: a structure from its text (the format of docs/formats.md), named "test" in the
// messages of input errors.
#pragma once

#include <string_view>

#include "termes/io/structure_format.hpp"
#include "termes/model/structure.hpp"

namespace termes::testing {

inline Structure parse(std::string_view text) { return parse_structure(text, "test"); }

}  // namespace termes::testing
