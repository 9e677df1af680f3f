// A program of its own on the installed toolkit (termes::compilers, termes::io): reads a
// structure, compiles it with every compiler of the registry, and checks every map with the one
// validator. Usage: compile_and_validate STRUCTURE.txt. Exits 0 when the default compiler finds
// a map, every map is valid and no compiler calls the (buildable) structure unbuildable; 1
// otherwise; 2 for bad input.
#include <cstdio>
#include <exception>
#include <string>

#include "bfd/registry.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/validator.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: compile_and_validate STRUCTURE.txt\n");
    return 2;
  }
  termes::Structure structure;
  try {
    structure = termes::read_structure_file(argv[1]);
  } catch (const termes::InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }
  bool ok = true;
  for (const termes::Compiler* compiler : termes::builtin_compilers().compilers()) {
    termes::CompileOptions options;
    options.time_limit_seconds = 20;
    const termes::CompileResult result = termes::run_compiler(*compiler, structure, options);
    std::string verdict = termes::to_string(result.status);
    if (result.map) {
      // run_compiler validated it already; a user checks maps from anywhere the same way.
      const termes::ValidationReport report = termes::validate_map(structure, *result.map);
      verdict += ", " + report.summary();
      ok = ok && report.valid();
    }
    if (compiler->name() == termes::default_compiler_name)
      ok = ok && result.status == termes::CompileStatus::map;
    ok = ok && result.status != termes::CompileStatus::unbuildable;
    std::printf("%-13s %s\n", compiler->name().c_str(), verdict.c_str());
  }
  return ok ? 0 : 1;
}
