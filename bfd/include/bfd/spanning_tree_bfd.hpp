// bfd: breadth-first disassembly (Sec. 6, Alg. 1) as in the paper (Sec. 6, version 2): a spanning
// tree of the unvisited locations, built breadth-first from the start along traversable edges
// with Boost.Graph, answers most connectivity questions at once.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "bfd/disassembly.hpp"
#include "bfd/unremoved_graph.hpp"
#include "termes/compilers/compiler.hpp"

namespace termes::bfd {

// Removing a leaf of a spanning tree of the unremoved part leaves a spanning tree of the rest, so
// a leaf needs no check. For a non-leaf v, the full check is a breadth-first search from the
// start avoiding v; when it reaches everything, its search tree is exactly the spanning tree of
// the unremoved part after v's removal, so it is kept and becomes the tree when v is removed
// (the rebuild after a non-leaf removal costs nothing extra). If anything else changes the
// unremoved part, the tree is rebuilt lazily, at the next question.
class SpanningTreeConnectivity {
 public:
  explicit SpanningTreeConnectivity(const DisassemblyState& state);
  // Builds the first tree; the unremoved part is connected iff it spans everything.
  bool unremoved_part_connected();
  bool keeps_connected(const RemovalNeighbourhood& candidate);
  void on_removed(const RemovalNeighbourhood& removed);
  void add_statistics(CompileStatistics& statistics) const;

  // For tests: whether v is a leaf of the current tree (building it if needed).
  bool is_leaf(Index v);

 private:
  struct Tree {
    std::vector<Index> parent;              // per cell; no_index for the start
    std::vector<std::uint8_t> child_count;  // per cell
  };
  // Breadth-first tree of the unremoved locations other than `excluded`, into `tree`. Returns the
  // number of locations it spans.
  std::size_t build(Tree& tree, Index excluded);
  void ensure_current_tree();

  const DisassemblyState& state_;
  BreadthFirstSearcher searcher_;
  Tree tree_;            // spans the unremoved part when tree_is_current_
  Tree candidate_tree_;  // spans the unremoved part without candidate_for_
  Index candidate_for_ = no_index;
  bool tree_is_current_ = false;
  std::uint64_t leaf_checks_ = 0;
  std::uint64_t full_checks_ = 0;
  std::uint64_t trees_built_ = 0;        // lazy rebuilds, the first tree included
  std::uint64_t trees_from_checks_ = 0;  // full-check trees that became the tree
};

// "bfd" in the registry.
std::unique_ptr<Compiler> make_spanning_tree_bfd_compiler();

}  // namespace termes::bfd
