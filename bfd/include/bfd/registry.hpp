// Every compiler of the project, by the names of docs/compilers.md: the one registry that the CLI,
// termes-bench and the tests use.
#pragma once

#include "termes/compiler.hpp"

namespace termes {

// The registry with all built-in compilers, `exact` first (the default of `termes compile`).
const CompilerRegistry& builtin_compilers();

// The name `termes compile` uses when --compiler is not given.
inline constexpr const char* default_compiler_name = "exact";

}  // namespace termes
