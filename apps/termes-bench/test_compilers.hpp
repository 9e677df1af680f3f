// Compilers that misbehave on purpose, so that the tests of termes-bench can check its timeout
// and crash handling without depending on how fast a real compiler is on the test machine.
// Only the hidden option --with-test-compilers adds them; they are not in the registry.
#pragma once

#include <memory>
#include <vector>

#include "termes/compilers/compiler.hpp"

namespace termes::bench_cli {

// test-stall: sleeps (up to 120 s, then says undecided) - a run that cannot meet a time limit.
// test-crash: calls std::abort() - a run that dies of a signal.
// test-memory: allocates 16 MiB blocks up to 1 GiB of address space - out of memory under
//              --memory-limit below that, undecided otherwise.
std::vector<std::unique_ptr<Compiler>> make_test_compilers();

}  // namespace termes::bench_cli
