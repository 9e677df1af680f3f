// The registry of compilers by name, and its one instance with every compiler of the project
// (by the names of docs/compilers.md): what the CLI, termes-bench, the Python module and the
// tests use. It lives at the top of the libraries because it knows them all.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "termes/compilers/compiler.hpp"

namespace termes {

class CompilerRegistry {
 public:
  // Throws std::logic_error for a second compiler of the same name, or declared options with
  // the same name or a default they do not allow.
  void add(std::unique_ptr<Compiler> compiler);
  const Compiler* find(std::string_view name) const;  // nullptr if unknown
  std::vector<const Compiler*> compilers() const;     // in registration order
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<Compiler>> compilers_;
};

// The registry with all built-in compilers, `exact` first (the default of `termes compile`).
const CompilerRegistry& builtin_compilers();

// The name `termes compile` uses when --compiler is not given.
inline constexpr const char* default_compiler_name = "exact";

}  // namespace termes
