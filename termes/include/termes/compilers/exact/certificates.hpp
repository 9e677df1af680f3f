// Exact certificates of unbuildability: sound conditions under which no valid map exists, each
// checked in (near-)linear time and explained by a readable reason. They prove "unbuildable";
// finding none proves nothing. See docs/compilers.md for the proofs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "termes/model/structure.hpp"

namespace termes {

enum class CertificateKind {
  disconnected,             // some location cannot be reached along traversable steps
  exit_between_neighbours,  // Property 2 at an exit: it has W and E (or N and S) neighbours
  adjacent_exits,           // the edge between two exits would leave one of them
  cut_vertex,               // the traversable graph plus start-exits edge is not 2-connected
  forced_opposing_inputs,   // both opposite neighbours of a location must come before it
  sinkless_ring,            // a closed ring of locations none of which can receive from both sides
};
const char* to_string(CertificateKind kind);

struct UnbuildabilityCertificate {
  CertificateKind kind;
  std::vector<Index> locations;  // the location the reason is about first
  std::string reason;
};

// Each check returns a certificate or nothing. They assume a well-formed structure.

// Breadth-first search from the start along traversable steps.
std::optional<UnbuildabilityCertificate> check_connected(const Structure& s);
// Exits: Property 2 at an exit (an exit comes after all its neighbours) and adjacent exits.
std::optional<UnbuildabilityCertificate> check_exits(const Structure& s);
// Lempel-Even-Cederbaum (1967): a valid map orients the traversable graph as a bipolar
// orientation from the start to the exits, so that graph with the exits merged into one vertex
// and an edge from it to the start must be 2-vertex-connected. Boost.Graph articulation points.
std::optional<UnbuildabilityCertificate> check_biconnected(const Structure& s);
// All cut vertices of that graph, as cells (all exits when the merged exits are one), sorted;
// empty iff check_biconnected finds nothing. Requires a connected traversable graph.
std::vector<Index> bipolar_cut_locations(const Structure& s);
// Forced order plus Property 2: neighbour y of v comes before v in every valid assembly order if
// y is the start, if y dominates v (every start-to-v path avoiding exits passes y), or if v
// post-dominates y (every y-to-exit path avoiding the start passes v). If both neighbours of an
// opposite pair must come before v, v receives inputs from both: Property 2 fails.
// Boost.Graph Lengauer-Tarjan dominator trees.
std::optional<UnbuildabilityCertificate> check_forced_opposing_inputs(const Structure& s);

// A closed walk of neighbouring locations (a ring, as around a keep in a moat) on which no
// location can be a sink, that is, receive along both of its ring edges: not where the ring runs
// straight through it (Property 2), not where the ring turns at a location without another
// traversable neighbour to leave by (it needs a traversable outgoing edge), not at the start;
// and no exit on it. Then every ring edge points the same way round and the ring is a directed
// cycle (Property 1). Found as a cycle among the ring's darts in linear time
// (docs/compilers.md, "Certificates of unbuildability").
std::optional<UnbuildabilityCertificate> check_sinkless_rings(const Structure& s);

// All of the above, cheapest first.
std::optional<UnbuildabilityCertificate> find_unbuildability_certificate(const Structure& s);

}  // namespace termes
