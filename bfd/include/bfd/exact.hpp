// `exact`: a compiler that is complete and, whenever breadth-first disassembly succeeds, as fast
// as bfd-planar. See docs/compilers.md, "exact".
#pragma once

#include <memory>
#include <vector>

#include "termes/compiler.hpp"

namespace termes::bfd {

// The greedy disassembly policies compared by the completeness study (all incomplete).
enum class GreedyPolicy {
  breadth_first,        // Alg. 1 as bfd-planar runs it: FIFO, retry on rediscovery
  patient_fifo,         // FIFO, a blocked location is retried whenever a neighbour is removed
  farthest_from_start,  // the same retries, farthest from the start (along traversable steps) first
};
const char* to_string(GreedyPolicy policy);

// One greedy disassembly with the planar cut-vertex test: a map, or undecided (stuck/limit).
// `removal_order`, if given, receives what it removed, in order.
CompileResult greedy_disassembly(const Structure& structure, const CompileOptions& options,
                                 GreedyPolicy policy, std::vector<Index>* removal_order = nullptr);

// "exact" in the registry, the default of `termes compile`.
std::unique_ptr<Compiler> make_exact_compiler();

}  // namespace termes::bfd
