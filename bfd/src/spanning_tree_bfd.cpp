// bfd (Sec. 6, version 2): Alg. 1 with a breadth-first spanning tree of the unvisited locations;
// leaves are removed without a check, other locations get the full check.
#include "bfd/spanning_tree_bfd.hpp"

namespace termes::bfd {

SpanningTreeConnectivity::SpanningTreeConnectivity(const DisassemblyState& state)
    : state_(state), searcher_(state.structure().cell_count()) {
  const std::size_t cells = state.structure().cell_count();
  for (Tree* tree : {&tree_, &candidate_tree_}) {
    tree->parent.assign(cells, no_index);
    tree->child_count.assign(cells, 0);
  }
}

std::size_t SpanningTreeConnectivity::build(Tree& tree, Index excluded) {
  const Index start = state_.structure().start();
  tree.parent[start] = no_index;
  tree.child_count[start] = 0;
  // Only the cells reached are written; the others keep stale values but are never read, since
  // questions concern unremoved locations and the tree spans all of them when it is used.
  return searcher_.search(unremoved_traversable_graph(state_, excluded), start,
                          [&tree](Index parent, Index child) {
                            tree.parent[child] = parent;
                            tree.child_count[child] = 0;
                            ++tree.child_count[parent];
                          });
}

void SpanningTreeConnectivity::ensure_current_tree() {
  if (tree_is_current_) return;
  build(tree_, no_index);
  ++trees_built_;
  tree_is_current_ = true;
}

bool SpanningTreeConnectivity::is_leaf(Index v) {
  ensure_current_tree();
  return tree_.child_count[v] == 0;
}

bool SpanningTreeConnectivity::unremoved_part_connected() {
  if (!state_.is_unremoved_location(state_.structure().start())) return false;
  const std::size_t spanned = build(tree_, no_index);
  ++trees_built_;
  tree_is_current_ = spanned == state_.remaining();  // otherwise no spanning tree exists
  return tree_is_current_;
}

bool SpanningTreeConnectivity::keeps_connected(const RemovalNeighbourhood& candidate) {
  const Index v = candidate.location;
  if (is_leaf(v)) {
    ++leaf_checks_;
    return true;
  }
  ++full_checks_;
  const bool connected = build(candidate_tree_, v) + 1 == state_.remaining();
  candidate_for_ = connected ? v : no_index;
  return connected;
}

void SpanningTreeConnectivity::on_removed(const RemovalNeighbourhood& removed) {
  const Index v = removed.location;
  if (v == state_.structure().start()) {
    tree_is_current_ = false;  // the last location: nothing is left to span
  } else if (tree_is_current_ && tree_.child_count[v] == 0) {
    --tree_.child_count[tree_.parent[v]];  // a leaf: the rest of the tree still spans
  } else if (candidate_for_ == v) {
    std::swap(tree_, candidate_tree_);  // the full check's tree spans the rest
    ++trees_from_checks_;
    tree_is_current_ = true;
  } else {
    tree_is_current_ = false;
  }
  candidate_for_ = no_index;
}

void SpanningTreeConnectivity::add_statistics(CompileStatistics& statistics) const {
  statistics.extra.emplace_back("leaf_checks", static_cast<double>(leaf_checks_));
  statistics.extra.emplace_back("full_checks", static_cast<double>(full_checks_));
  statistics.extra.emplace_back("trees_built", static_cast<double>(trees_built_));
  statistics.extra.emplace_back("trees_from_full_checks", static_cast<double>(trees_from_checks_));
}

std::unique_ptr<Compiler> make_spanning_tree_bfd_compiler() {
  return std::make_unique<BreadthFirstDisassemblyCompiler<SpanningTreeConnectivity>>(
      "bfd",
      "breadth-first disassembly (Sec. 6, Alg. 1) with a breadth-first spanning tree "
      "(Boost.Graph): leaves need no check; incomplete");
}

}  // namespace termes::bfd
