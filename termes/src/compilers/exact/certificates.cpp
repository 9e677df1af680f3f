#include "termes/compilers/exact/certificates.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/biconnected_components.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include "termes/model/grid.hpp"

namespace termes {

const char* to_string(CertificateKind kind) {
  switch (kind) {
    case CertificateKind::disconnected:
      return "disconnected";
    case CertificateKind::exit_between_neighbours:
      return "exit-between-neighbours";
    case CertificateKind::adjacent_exits:
      return "adjacent-exits";
    case CertificateKind::cut_vertex:
      return "cut-vertex";
    case CertificateKind::forced_opposing_inputs:
      return "forced-opposing-inputs";
    case CertificateKind::sinkless_ring:
      return "sinkless-ring";
  }
  return "?";
}

namespace {

std::string at(const Structure& s, Index i) { return format_cell(s, i); }

// Locations reached from `sources` along traversable steps that avoid cells with blocked[] set.
std::vector<std::uint8_t> reach(const Structure& s, const std::vector<Index>& sources,
                                const std::vector<std::uint8_t>& blocked) {
  std::vector<Index> open_sources;
  for (const Index v : sources)
    if (!blocked[v]) open_sources.push_back(v);
  const auto open = [&blocked](Index v) { return blocked[v] == 0; };
  return reachable_from(LocationGraph(s, open, TraversableStep{&s}), open_sources);
}

// The locations numbered densely, with all exits sharing one vertex (for the bipolar test) or
// each location its own (for dominators).
struct VertexNumbering {
  std::vector<std::uint32_t> vertex_of;  // per cell; ~0u for non-locations
  std::vector<Index> cell_of;            // per vertex: a representative cell
  std::uint32_t count = 0;
};

}  // namespace

std::optional<UnbuildabilityCertificate> check_connected(const Structure& s) {
  const std::vector<std::uint8_t> none(s.cell_count(), 0);
  const auto seen = reach(s, {s.start()}, none);
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.is_location(i) && !seen[i]) {
      // What walls the unreached part off: its edges to reached locations are cliffs (steps of
      // two bricks or more); where it has none, holes alone part it from the rest.
      std::size_t unreached = 0, cliffs = 0;
      for (Index v = 0; v < s.cell_count(); ++v) {
        if (!s.is_location(v) || seen[v]) continue;
        ++unreached;
        for (const Direction d : all_directions)
          if (const Index u = s.neighbour(v, d); u != no_index && seen[u]) ++cliffs;
      }
      return UnbuildabilityCertificate{
          CertificateKind::disconnected,
          {i, s.start()},
          fmt::format("{} cannot be reached from the start {} along traversable steps (height "
                      "difference at most 1), so no map can satisfy Property 4. {} location{} "
                      "{} cut off {}",
                      at(s, i), at(s, s.start()), unreached, unreached == 1 ? "" : "s",
                      unreached == 1 ? "is" : "are",
                      cliffs > 0 ? fmt::format("by a ring of cliffs ({} steep step{} to the rest; "
                                               "a ramp across one would mend it)",
                                               cliffs, cliffs == 1 ? "" : "s")
                                 : std::string("by holes (no neighbour joins them to the rest; a "
                                               "location in a hole between would)"))};
    }
  return std::nullopt;
}

std::optional<UnbuildabilityCertificate> check_exits(const Structure& s) {
  for (const Index e : s.exits()) {
    for (const auto& [a, b] : {std::pair{Direction::west, Direction::east},
                               std::pair{Direction::north, Direction::south}}) {
      const Index na = s.neighbour(e, a), nb = s.neighbour(e, b);
      if (na != no_index && nb != no_index)
        return UnbuildabilityCertificate{
            CertificateKind::exit_between_neighbours,
            {e, na, nb},
            fmt::format("the exit {} lies between {} and {}: an exit only receives, so it would "
                        "get inputs from both sides (Property 2)",
                        at(s, e), at(s, na), at(s, nb))};
    }
    for (const Direction d : all_directions) {
      const Index n = s.neighbour(e, d);
      if (n != no_index && s.is_exit(n))
        return UnbuildabilityCertificate{
            CertificateKind::adjacent_exits,
            {e, n},
            fmt::format("the exits {} and {} are neighbours: the edge between them would leave "
                        "one of them, but exits only receive",
                        at(s, e), at(s, n))};
    }
  }
  return std::nullopt;
}

namespace {

// The traversable graph with all exits merged into one vertex (number 0) and an edge from the
// start to it, and its articulation points (Boost.Graph, Hopcroft-Tarjan), sorted.
struct BipolarCutVertices {
  VertexNumbering numbering;
  std::vector<std::uint32_t> cut_vertices;
};

BipolarCutVertices bipolar_cut_vertices(const Structure& s) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  BipolarCutVertices out;
  VertexNumbering& numbering = out.numbering;
  numbering.vertex_of.assign(s.cell_count(), ~0u);
  const std::uint32_t merged_exits = 0;
  numbering.cell_of.push_back(s.exits().front());
  numbering.count = 1;
  for (Index i = 0; i < s.cell_count(); ++i) {
    if (!s.is_location(i)) continue;
    if (s.is_exit(i)) {
      numbering.vertex_of[i] = merged_exits;
      continue;
    }
    numbering.vertex_of[i] = numbering.count++;
    numbering.cell_of.push_back(i);
  }
  Graph g(numbering.count);
  for (Index u = 0; u < s.cell_count(); ++u) {
    if (!s.is_location(u)) continue;
    for (const Direction d : {Direction::east, Direction::south}) {
      const Index v = s.neighbour(u, d);
      if (v != no_index && s.traversable(u, v) && numbering.vertex_of[u] != numbering.vertex_of[v])
        boost::add_edge(numbering.vertex_of[u], numbering.vertex_of[v], g);
    }
  }
  boost::add_edge(numbering.vertex_of[s.start()], merged_exits, g);
  boost::articulation_points(g, std::back_inserter(out.cut_vertices));
  std::sort(out.cut_vertices.begin(), out.cut_vertices.end());
  return out;
}

}  // namespace

std::vector<Index> bipolar_cut_locations(const Structure& s) {
  const BipolarCutVertices cuts = bipolar_cut_vertices(s);
  std::vector<Index> cells;
  for (const std::uint32_t v : cuts.cut_vertices)
    if (v == 0)
      cells.insert(cells.end(), s.exits().begin(), s.exits().end());
    else
      cells.push_back(cuts.numbering.cell_of[v]);
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::optional<UnbuildabilityCertificate> check_biconnected(const Structure& s) {
  const BipolarCutVertices cuts = bipolar_cut_vertices(s);
  const VertexNumbering& numbering = cuts.numbering;
  const std::vector<std::uint32_t>& cut_vertices = cuts.cut_vertices;
  const std::uint32_t merged_exits = 0;
  if (cut_vertices.empty()) return std::nullopt;
  // Prefer a location over the merged exits for the explanation, then the lowest cell.
  const auto cut = cut_vertices.size() > 1 && cut_vertices.front() == merged_exits
                       ? cut_vertices[1]
                       : cut_vertices.front();
  // Find a location that is cut off from the start (or, if the start is the cut vertex, from the
  // exits) once the cut vertex is removed.
  std::vector<std::uint8_t> blocked(s.cell_count(), 0);
  if (cut == merged_exits)
    for (const Index e : s.exits()) blocked[e] = 1;
  else
    blocked[numbering.cell_of[cut]] = 1;
  const bool cut_is_start = cut != merged_exits && numbering.cell_of[cut] == s.start();
  // With the start-exits edge, the start and exits are one side unless one of them is the cut.
  std::vector<Index> side_sources;
  if (!cut_is_start) side_sources.push_back(s.start());
  if (cut != merged_exits)
    for (const Index e : s.exits()) side_sources.push_back(e);
  const auto seen = reach(s, side_sources, blocked);
  Index cut_off = no_index;
  std::size_t beyond = 0;  // the locations cut off
  for (Index i = 0; i < s.cell_count(); ++i)
    if (s.is_location(i) && !blocked[i] && !seen[i]) {
      if (cut_off == no_index) cut_off = i;
      ++beyond;
    }
  const std::string what =
      cut == merged_exits ? std::string("the exits") : at(s, numbering.cell_of[cut]);
  const std::string from = cut_is_start          ? "the exits"
                           : cut == merged_exits ? "the start"
                                                 : "the start and the exits";
  std::vector<Index> cells{cut == merged_exits ? s.exits().front() : numbering.cell_of[cut]};
  if (cut_off != no_index) cells.push_back(cut_off);
  return UnbuildabilityCertificate{
      CertificateKind::cut_vertex, cells,
      fmt::format(
          "{} {} a cut vertex: without {}, {} is cut off from {} along traversable steps. "
          "A valid map is a bipolar orientation from the start to the exits, which needs "
          "the traversable graph plus an edge from the start to the exits to be "
          "2-connected (Lempel, Even, Cederbaum 1967). {}",
          what, cut == merged_exits ? "are" : "is", cut == merged_exits ? "them" : "it",
          cut_off != no_index ? at(s, cut_off) : std::string("a location"), from,
          beyond > 0 ? fmt::format("The {} location{} there (an island, a pocket) {} "
                                   "reached and left through {} alone; a second "
                                   "traversable way in or out would mend it",
                                   beyond, beyond == 1 ? "" : "s", beyond == 1 ? "is" : "are", what)
                     : std::string())};
}

namespace {

// Dominance in the traversable graph over the locations that are not `excluded`, from a
// virtual root joined to `root_neighbours`. The graph is symmetric, so a dominates b iff removing
// a separates b from the root: b lies in the depth-first subtree of a child c of a whose lowpoint
// does not reach above a (Hopcroft-Tarjan). Boost.Graph's biconnected_components provides the
// depth-first discover times, lowpoints and parents without recursion (Boost's
// lengauer_tarjan_dominator_tree recurses as deep as the search tree, which overflows the stack
// on grids of a million cells).
class DominatorTree {
 public:
  DominatorTree(const Structure& s, const std::vector<std::uint8_t>& excluded,
                const std::vector<Index>& root_neighbours)
      : structure_(s) {
    using Graph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                              boost::property<boost::edge_index_t, std::size_t>>;
    vertex_of_.assign(s.cell_count(), ~0u);
    std::uint32_t count = 1;  // vertex 0 is the virtual root
    for (Index i = 0; i < s.cell_count(); ++i)
      if (s.is_location(i) && !excluded[i]) vertex_of_[i] = count++;
    Graph g(count);
    std::size_t edges = 0;
    for (const Index r : root_neighbours)
      if (vertex_of_[r] != ~0u) boost::add_edge(0, vertex_of_[r], edges++, g);
    for (Index u = 0; u < s.cell_count(); ++u) {
      if (vertex_of_[u] == ~0u) continue;
      for (const Direction d : {Direction::east, Direction::south}) {
        const Index v = s.neighbour(u, d);
        if (v != no_index && vertex_of_[v] != ~0u && s.traversable(u, v))
          boost::add_edge(vertex_of_[u], vertex_of_[v], edges++, g);
      }
    }
    std::vector<std::size_t> component(edges);
    discover_.assign(count, 0);
    lowpoint_.assign(count, 0);
    std::vector<Graph::vertex_descriptor> parent(count);
    const auto index = boost::get(boost::vertex_index, g);
    boost::biconnected_components(
        g, boost::make_iterator_property_map(component.begin(), boost::get(boost::edge_index, g)),
        boost::make_function_output_iterator([](auto) {}),
        boost::discover_time_map(boost::make_iterator_property_map(discover_.begin(), index))
            .lowpoint_map(boost::make_iterator_property_map(lowpoint_.begin(), index))
            .predecessor_map(boost::make_iterator_property_map(parent.begin(), index)));
    // The search starts at vertex 0; vertices it does not reach from there get later trees.
    // Subtree sizes by decreasing discover time (children are discovered after parents).
    // Boost counts discover times from 1.
    std::vector<std::uint32_t> by_time(count);
    for (std::uint32_t v = 0; v < count; ++v) by_time[discover_[v] - 1] = v;
    subtree_size_.assign(count, 1);
    parent_.assign(parent.begin(), parent.end());
    reached_.assign(count, 0);
    reached_[0] = 1;
    for (std::uint32_t t = 1; t < count; ++t) {
      const std::uint32_t v = by_time[t];
      reached_[v] = parent_[v] != v && reached_[parent_[v]];
    }
    // in_subtree compares discover times with subtree sizes: both count vertices.
    for (std::uint32_t t = count; t-- > 1;) {
      const std::uint32_t v = by_time[t];
      if (parent_[v] != v) subtree_size_[parent_[v]] += subtree_size_[v];
    }
  }

  // True iff every path from the root to cell b passes cell a (a != b, both reached).
  bool dominates(Index a, Index b) const {
    const std::uint32_t va = vertex_of_[a], vb = vertex_of_[b];
    if (va == ~0u || vb == ~0u || va == vb || !reached_[va] || !reached_[vb]) return false;
    if (!in_subtree(vb, va)) return false;
    // The child of a whose subtree holds b is one of a's (at most four) grid neighbours.
    for (const Direction d : all_directions) {
      const Index n = structure_.neighbour(a, d);
      if (n == no_index) continue;
      const std::uint32_t child = vertex_of_[n];
      if (child != ~0u && parent_[child] == va && in_subtree(vb, child))
        return lowpoint_[child] >= discover_[va];
    }
    return false;
  }

 private:
  bool in_subtree(std::uint32_t v, std::uint32_t root) const {
    return discover_[root] <= discover_[v] && discover_[v] < discover_[root] + subtree_size_[root];
  }

  const Structure& structure_;
  std::vector<std::uint32_t> vertex_of_;
  std::vector<std::size_t> discover_, lowpoint_;
  std::vector<std::size_t> parent_;
  std::vector<std::uint32_t> subtree_size_;
  std::vector<std::uint8_t> reached_;
};

}  // namespace

std::optional<UnbuildabilityCertificate> check_forced_opposing_inputs(const Structure& s) {
  std::vector<std::uint8_t> exits(s.cell_count(), 0), start_only(s.cell_count(), 0);
  for (const Index e : s.exits()) exits[e] = 1;
  start_only[s.start()] = 1;
  // Assembly (Sec. 6.1 read forwards): a placed location has an earlier traversable neighbour
  // that is not an exit, so every start-to-v path avoiding exits meets v's dominators first.
  const DominatorTree from_start(s, exits, {s.start()});
  // Each unplaced location still reaches an exit through unplaced locations (never the start),
  // so whatever v post-dominates is placed before v.
  const DominatorTree from_exits(s, start_only, s.exits());

  const auto why_before = [&](Index y, Index v) -> std::string {
    if (y == s.start()) return fmt::format("{} is the start", at(s, y));
    if (!s.is_exit(y) && from_start.dominates(y, v))
      return fmt::format("every traversable path from the start to {} passes {}", at(s, v),
                         at(s, y));
    if (from_exits.dominates(v, y))
      return fmt::format("every traversable path from {} to an exit passes {}", at(s, y), at(s, v));
    return {};
  };
  for (Index v = 0; v < s.cell_count(); ++v) {
    if (!s.is_location(v) || s.is_start(v) || s.is_exit(v)) continue;
    for (const auto& [a, b] : {std::pair{Direction::west, Direction::east},
                               std::pair{Direction::north, Direction::south}}) {
      const Index na = s.neighbour(v, a), nb = s.neighbour(v, b);
      if (na == no_index || nb == no_index) continue;
      const std::string why_a = why_before(na, v);
      if (why_a.empty()) continue;
      const std::string why_b = why_before(nb, v);
      if (why_b.empty()) continue;
      return UnbuildabilityCertificate{
          CertificateKind::forced_opposing_inputs,
          {v, na, nb},
          fmt::format("{} must be built after both its {} neighbour {} ({}) and its {} neighbour "
                      "{} ({}), so it would get inputs from both sides (Property 2)",
                      at(s, v), to_string(a), at(s, na), why_a, to_string(b), at(s, nb), why_b)};
    }
  }
  return std::nullopt;
}

std::optional<UnbuildabilityCertificate> check_sinkless_rings(const Structure& s) {
  // Darts v -> neighbour in direction d, numbered 4 v + d. From the dart arriving at v from
  // direction `back` the ring may go on toward `ahead` iff v cannot be a sink there.
  const auto no_sink_at = [&](Index v, Direction back, Direction ahead) {
    if (s.is_exit(v)) return false;
    if (s.is_start(v) || ahead == opposite(back)) return true;
    for (const Direction d : all_directions) {
      if (d == back || d == ahead) continue;
      if (const Index u = s.neighbour(v, d); u != no_index && s.traversable(u, v)) return false;
    }
    return true;
  };
  const auto dart = [](Index v, Direction d) {
    return 4 * static_cast<std::uint64_t>(v) + static_cast<unsigned>(d);
  };
  // Iterative depth-first search over the darts; a dart met again while on the stack closes a
  // ring.
  enum : std::uint8_t { unseen, on_stack, done };
  std::vector<std::uint8_t> state(4 * static_cast<std::uint64_t>(s.cell_count()), unseen);
  struct Frame {
    Index head;      // the dart's head
    Direction back;  // the direction from the head back to its tail
    unsigned next;   // the next direction to try ahead
  };
  std::vector<Frame> stack;
  for (Index root = 0; root < s.cell_count(); ++root) {
    if (!s.is_location(root)) continue;
    for (const Direction d0 : all_directions) {
      const Index first_head = s.neighbour(root, d0);
      if (first_head == no_index || state[dart(root, d0)] != unseen) continue;
      state[dart(root, d0)] = on_stack;
      stack.push_back({first_head, opposite(d0), 0});
      while (!stack.empty()) {
        Frame& top = stack.back();
        if (top.next == 4) {
          const Index tail = s.neighbour(top.head, top.back);
          state[dart(tail, opposite(top.back))] = done;
          stack.pop_back();
          continue;
        }
        const auto ahead = static_cast<Direction>(top.next++);
        const Index w = s.neighbour(top.head, ahead);
        if (ahead == top.back || w == no_index || !no_sink_at(top.head, top.back, ahead)) continue;
        const std::uint64_t d = dart(top.head, ahead);
        if (state[d] == done) continue;
        if (state[d] == on_stack) {
          // The ring: the heads of the darts from d's place on the stack to the top, then d's.
          std::vector<Index> ring;
          std::size_t k = stack.size();
          while (k-- > 0) {
            const Frame& f = stack[k];
            ring.push_back(f.head);
            if (s.neighbour(f.head, f.back) == top.head && opposite(f.back) == ahead) break;
          }
          std::reverse(ring.begin(), ring.end());
          // Its corners, where a way in or out would break it, named for the designer.
          std::vector<Index> corners;
          for (std::size_t i = 0; i < ring.size(); ++i) {
            const Cell a = s.cell(ring[(i + ring.size() - 1) % ring.size()]);
            const Cell b = s.cell(ring[(i + 1) % ring.size()]);
            if (a.row != b.row && a.col != b.col) corners.push_back(ring[i]);
          }
          constexpr std::size_t listed = 8;
          std::string named;
          for (std::size_t i = 0; i < corners.size() && i < listed; ++i) {
            named += i == 0 ? "" : " ";
            named += at(s, corners[i]);
          }
          if (corners.size() > listed)
            named += fmt::format(" and {} more", corners.size() - listed);
          const std::size_t length = ring.size();
          return UnbuildabilityCertificate{
              CertificateKind::sinkless_ring, std::move(ring),
              fmt::format(
                  "the ring of {} locations with corners {} cannot be built: no location on it "
                  "can receive from both of its ring neighbours (where the ring runs straight, "
                  "Property 2 forbids it; at its {} corners the location has no other traversable "
                  "neighbour to leave by; no exit lies on it), so every ring edge would point the "
                  "same way round, a directed cycle (Property 1). A traversable way into or out "
                  "of one of its corners (a bridge, a ramp, a location where a hole is) would "
                  "break it",
                  length, named, corners.size())};
        }
        state[d] = on_stack;
        stack.push_back({w, opposite(ahead), 0});
      }
    }
  }
  return std::nullopt;
}

std::optional<UnbuildabilityCertificate> find_unbuildability_certificate(const Structure& s) {
  if (auto c = check_exits(s)) return c;
  if (auto c = check_connected(s)) return c;
  if (auto c = check_biconnected(s)) return c;
  if (auto c = check_sinkless_rings(s)) return c;
  return check_forced_opposing_inputs(s);
}

}  // namespace termes
