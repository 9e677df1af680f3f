// What both Gecode programs of compare.sh do after building their model: depth-first search
// for all solutions, then one line "solutions=K nodes=A failures=B seconds=T", the seconds
// counted from `start` (model construction included, as csp-examples counts them).
#pragma once

#include <gecode/search.hh>

#include <chrono>
#include <cstdio>

template <class Model>
int print_all_solutions(Model* root, std::chrono::steady_clock::time_point start) {
  Gecode::DFS<Model> engine(root);
  delete root;
  unsigned long long solutions = 0;
  while (Model* solution = engine.next()) {
    ++solutions;
    delete solution;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Gecode::Search::Statistics statistics = engine.statistics();
  std::printf("solutions=%llu nodes=%lu failures=%lu seconds=%.6f\n", solutions,
              static_cast<unsigned long>(statistics.node),
              static_cast<unsigned long>(statistics.fail), seconds);
  return 0;
}
