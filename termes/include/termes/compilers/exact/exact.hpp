// `exact`, the default compiler: complete and, whenever breadth-first disassembly succeeds, as
// fast as bfd-planar. Certificates, then two greedy disassemblies, then the face encoding on a
// SAT solver (docs/compilers.md, "exact").
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "termes/compilers/compiler.hpp"

namespace termes {

// One greedy disassembly: a map, or undecided (stuck or a limit). `removal_order`, if not
// null, receives what it removed, in order.
using GreedyDisassembly = std::function<CompileResult(const Structure&, const CompileOptions&,
                                                      std::vector<Index>* removal_order)>;

// The greedy phases exact runs before its solver. They are BFD compilers (bfd/greedy.hpp), a
// library that builds on this one, so the registry (bfd/registry.cpp) hands them over.
struct ExactPhases {
  GreedyDisassembly breadth_first;        // Alg. 1 exactly as bfd-planar runs it
  GreedyDisassembly farthest_from_start;  // patient retries, farthest from the start first
};

// "exact" in the registry, the default of `termes compile`.
std::unique_ptr<Compiler> make_exact_compiler(ExactPhases phases);

}  // namespace termes
