// Graph colouring on Gecode 6.2, used only by compare.sh to compare the TERMES CSP engine
// (csp/) with Gecode on the same model. Not part of the CMake build.
//
// Model: one variable per vertex with values 0..K-1; for every edge {u, v} the binary
// disequality c[u] != c[v] (a two-variable propagator that wakes when a variable is assigned,
// i.e. forward checking). The same model as csp-examples colouring (apps/csp-examples).
// Branching: smallest domain first, ties broken by the lowest index (INT_VAR_SIZE_MIN), values
// ascending (INT_VAL_MIN). Search: depth-first, all solutions.
//
// Usage: colouring-gecode FILE K   (FILE: DIMACS edge format, "p edge N M" and "e U V" lines)
// Prints: solutions=S nodes=A failures=B seconds=T
#include <gecode/int.hh>
#include <gecode/search.hh>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "all-solutions.hpp"

namespace {

struct Graph {
  int vertices = 0;
  std::vector<std::pair<int, int>> edges;  // 0-based
};

// Reads "p edge N M" and "e U V" (1-based) lines; other lines are ignored. Exits on bad input.
Graph read_dimacs(const char* path) {
  std::ifstream file(path);
  if (!file) {
    std::fprintf(stderr, "colouring-gecode: cannot open '%s'\n", path);
    std::exit(2);
  }
  Graph graph;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "p") {
      std::string format;
      fields >> format >> graph.vertices;
    } else if (kind == "e") {
      int u = 0, v = 0;
      fields >> u >> v;
      if (u < 1 || v < 1 || u > graph.vertices || v > graph.vertices) {
        std::fprintf(stderr, "colouring-gecode: %s: edge '%s' outside 1..%d\n", path, line.c_str(),
                     graph.vertices);
        std::exit(2);
      }
      graph.edges.emplace_back(u - 1, v - 1);
    }
  }
  return graph;
}

class Colouring : public Gecode::Space {
 public:
  Colouring(const Graph& graph, int colours) : colour_(*this, graph.vertices, 0, colours - 1) {
    for (const auto& [u, v] : graph.edges)
      Gecode::rel(*this, colour_[u], Gecode::IRT_NQ, colour_[v]);
    Gecode::branch(*this, colour_, Gecode::INT_VAR_SIZE_MIN(), Gecode::INT_VAL_MIN());
  }
  Colouring(Colouring& other) : Gecode::Space(other) { colour_.update(*this, other.colour_); }
  Gecode::Space* copy() override { return new Colouring(*this); }

 private:
  Gecode::IntVarArray colour_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s FILE K   (graph colouring, all solutions, K >= 1)\n", argv[0]);
    return 2;
  }
  char* end = nullptr;
  const long colours = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || colours < 1 || colours > 1000000) {
    std::fprintf(stderr, "%s: K must be an integer in 1..1000000, got '%s'\n", argv[0], argv[2]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const Graph graph = read_dimacs(argv[1]);
  return print_all_solutions(new Colouring(graph, static_cast<int>(colours)), start);
}
