// A model of its own on the installed CSP engine (termes::csp), as docs/csp-tutorial.md teaches:
// the Petersen graph coloured with three colours. Exits 0 when the first colouring is proper and
// the engine counts 120 colourings (Petersen's chromatic polynomial at 3: 120, also what
// `csp-examples colouring petersen --all` prints), 1 otherwise.
#include <array>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "csp/csp.hpp"

int main() {
  // Outer cycle 0-4, spokes to the inner vertices 5-9, inner pentagram.
  std::vector<std::pair<int, int>> edges;
  for (int k = 0; k < 5; ++k) {
    edges.emplace_back(k, (k + 1) % 5);
    edges.emplace_back(k, k + 5);
    edges.emplace_back(k + 5, (k + 2) % 5 + 5);
  }
  constexpr int colours = 3;

  csp::Model model;
  std::vector<csp::Variable> colour_of;
  for (int v = 0; v < 10; ++v)
    colour_of.push_back(model.add_variable("vertex " + std::to_string(v), 0, colours - 1));
  for (const auto& [a, b] : edges)
    model.add_binary(
        colour_of[a], colour_of[b], [](csp::Value x, csp::Value y) { return x != y; },
        std::to_string(a) + " != " + std::to_string(b));

  // The first colouring: a solution holds one value per variable, indexed by Variable::index.
  const csp::SolveResult first = csp::find_first(model);
  if (first.solutions.empty()) {
    std::puts("graph_colouring: no colouring found");
    return 1;
  }
  const csp::Solution& colouring = first.solutions[0];
  constexpr std::array<const char*, colours> names{"red", "green", "blue"};
  for (int v = 0; v < 10; ++v)
    std::printf("vertex %d: %s\n", v, names[colouring[colour_of[v].index]]);
  for (const auto& [a, b] : edges) {
    if (colouring[colour_of[a].index] == colouring[colour_of[b].index]) {
      std::printf("graph_colouring: vertices %d and %d share a colour\n", a, b);
      return 1;
    }
  }

  // Every colouring, counted (none stored).
  const csp::SolveResult all = csp::count_solutions(model);
  std::printf("colourings=%llu nodes=%llu failures=%llu\n",
              static_cast<unsigned long long>(all.statistics.solutions),
              static_cast<unsigned long long>(all.statistics.nodes),
              static_cast<unsigned long long>(all.statistics.failures));
  return all.complete() && all.statistics.solutions == 120 ? 0 : 1;
}
