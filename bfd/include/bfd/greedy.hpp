// Greedy disassemblies: Alg. 1 (Sec. 6) with the planar cut-vertex test under different
// frontier and retry policies. bfd-planar is the first; `exact` runs the first and the last
// before its solver, and the completeness study compares all three (docs/results.md).
#pragma once

#include <vector>

#include "termes/compilers/compiler.hpp"

namespace termes::bfd {

// The greedy disassembly policies (all incomplete).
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

}  // namespace termes::bfd
