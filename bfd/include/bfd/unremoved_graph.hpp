// The traversable graph of the unremoved locations ("the unvisited structure" of Sec. 6): the
// grid layer's implicit location graph (termes/model/grid.hpp) with the removed locations
// filtered out. Used with boost::breadth_first_visit by bfd (a spanning tree) and by the
// connectivity check before disassembly.
#pragma once

#include "bfd/removal_state.hpp"
#include "termes/model/grid.hpp"

namespace termes::bfd {

// The unremoved locations; `excluded` (if not no_index) counts as removed as well, to ask "what
// if it were removed?" without touching the state.
struct UnremovedLocation {
  const DisassemblyState* state = nullptr;
  Index excluded = no_index;
  bool operator()(Index v) const { return state->is_unremoved_location(v) && v != excluded; }
};

using UnremovedTraversableGraph = LocationGraph<UnremovedLocation, TraversableStep>;

inline UnremovedTraversableGraph unremoved_traversable_graph(const DisassemblyState& state,
                                                             Index excluded = no_index) {
  return UnremovedTraversableGraph(state.structure(), {&state, excluded}, {&state.structure()});
}

}  // namespace termes::bfd
