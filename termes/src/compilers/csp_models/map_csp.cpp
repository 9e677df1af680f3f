// The part shared by Edge-CSP (Sec. 4) and Location-CSP (Sec. 5); see termes/compilers/csp_models/map_csp.hpp.
#include "termes/compilers/csp_models/map_csp.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "termes/model/location_graph_faces.hpp"

namespace termes {

std::string join_names(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// ---- Local conditions ----

bool sink_source_satisfiable(const Neighbourhood& location, DirectionMask can_be_incoming,
                             DirectionMask can_be_outgoing) {
  const bool incoming_ok = location.is_start || (can_be_incoming & location.traversable) != 0;
  const bool outgoing_ok = location.is_exit || (can_be_outgoing & location.traversable) != 0;
  return incoming_ok && outgoing_ok;
}

bool locally_valid(const Neighbourhood& here, DirectionMask outgoing) {
  if ((outgoing & ~here.present) != 0) return false;
  const auto incoming = static_cast<DirectionMask>(here.present & ~outgoing);
  if (here.is_start && incoming != 0) return false;  // Property 5
  if (here.is_exit && outgoing != 0) return false;
  return !has_opposing_inputs(incoming) && sink_source_satisfiable(here, incoming, outgoing);
}

std::vector<DirectionMask> locally_valid_choices(const Neighbourhood& location) {
  std::vector<DirectionMask> choices;
  for (DirectionMask outgoing = 0; outgoing < 16; ++outgoing)
    if (locally_valid(location, outgoing)) choices.push_back(outgoing);
  return choices;
}

std::string explain_no_valid_choice(const Structure& s, Index location, const Neighbourhood& here) {
  const std::string cell = format_cell(s, location);
  if (here.is_exit && has_opposing_inputs(here.present))
    return fmt::format(
        "the exit {} has neighbours on opposite sides, so it would receive inputs "
        "from both (Property 2; an exit has only incoming edges)",
        cell);
  if (here.traversable == 0)
    return fmt::format("{} has no traversable neighbour, so no robot can reach or leave it", cell);
  if (!here.is_start && !here.is_exit && std::popcount(here.traversable) < 2)
    return fmt::format(
        "{} has only one traversable neighbour, but needs a traversable incoming "
        "and a traversable outgoing edge",
        cell);
  return fmt::format(
      "no choice of incoming and outgoing edges at {} satisfies Property 2 and "
      "the sink/source condition (a traversable way in and out)",
      cell);
}

std::vector<std::uint32_t> start_distances(const Structure& structure) {
  const LocationGraph adjacent_locations(structure);
  std::vector<std::uint32_t> distance(structure.cell_count(), unreached_distance);
  BreadthFirstSearcher searcher(structure.cell_count());
  std::uint32_t next_base = 0;  // distance of the next component's root
  const auto search_from = [&](Index root) {
    distance[root] = next_base;
    searcher.search(adjacent_locations, root,
                    [&](Index parent, Index child) { distance[child] = distance[parent] + 1; });
    for (const Index v : searcher.discovered()) next_base = std::max(next_base, distance[v] + 1);
  };
  search_from(structure.start());
  for (Index i = 0; i < structure.cell_count(); ++i)
    if (structure.is_location(i) && distance[i] == unreached_distance) search_from(i);
  for (Index i = 0; i < structure.cell_count(); ++i)
    if (!structure.is_location(i)) distance[i] = no_index;
  return distance;
}

bool properties_3_and_4_hold(const Structure& structure, std::span<const DirectionMask> outgoing) {
  const auto count = [](const std::vector<std::uint8_t>& reached) {
    return static_cast<std::size_t>(std::count(reached.begin(), reached.end(), 1));
  };
  // Property 4: forward from the start.
  const LocationGraph forward(structure, AnyLocation{}, [&](Index v, Direction d, Index n) {
    return (outgoing[v] & direction_bit(d)) != 0 && structure.traversable(v, n);
  });
  if (count(reachable_from(forward, structure.start())) != structure.location_count()) return false;
  // Property 3: backward from the exits.
  const LocationGraph backward(structure, AnyLocation{}, [&](Index v, Direction d, Index n) {
    return (outgoing[n] & direction_bit(opposite(d))) != 0 && structure.traversable(v, n);
  });
  return count(reachable_from(backward, structure.exits())) == structure.location_count();
}

// ---- The shared model ----

namespace {

// What the propagators that follow the map edge by edge share: each variable fixed directs the
// edges it decides (Location-CSP directs every edge twice, once from each end; the second time
// the edge is already there and skipped); the number of edges it added is the undo token, and
// undoing removes them newest first. Progress is reported here, since these hear about every
// fixed variable. after_added() lets a propagator prune once a variable's edges are in.
class EdgeByEdgePropagator : public csp::Propagator {
 public:
  EdgeByEdgePropagator(std::string name, const MapCspModel& model, std::vector<csp::Variable> scope)
      : Propagator(std::move(name), std::move(scope), csp::PropagatorWake::on_fix), model_(model) {}

  // Variables its own removals fix come back through next_fixed() in the same run, so every
  // run ends at the fixpoint.
  csp::PropagationStatus propagate(csp::Pruner& pruner) final {
    while (const std::optional<csp::Variable> x = pruner.next_fixed()) {
      std::array<DirectedEdge, 4> edges;
      const std::size_t count = model_.directed_edges(*x, pruner.domains().value(*x), edges);
      std::uint8_t added = 0;
      for (std::size_t k = 0; k < count; ++k) {
        switch (add(edges[k])) {
          case Added::already:
            break;
          case Added::added:
            edges[added++] = edges[k];
            break;
          case Added::rejected:
            for (; added > 0; --added) remove_newest();  // a failing run leaves no trace
            return csp::PropagationStatus::failed;
        }
      }
      pruner.save_for_undo(added);
      ++assigned_;
      if ((++assignments_ & 1023u) == 0 && model_.progress() != nullptr)
        model_.progress()->report("search: variables assigned", assigned_,
                                  model_.csp_model().variable_count());
      if (!after_added(pruner, std::span<const DirectedEdge>(edges.data(), added)))
        return csp::PropagationStatus::failed;
    }
    return csp::PropagationStatus::fixpoint;
  }

  void undo(const csp::DomainView&, std::uint64_t added) final {
    for (; added > 0; --added) remove_newest();
    --assigned_;
  }

 protected:
  enum class Added { already, added, rejected };
  // Directs one edge; `rejected` must leave no trace of it.
  virtual Added add(const DirectedEdge& edge) = 0;
  // Undoes the newest edge that add() accepted.
  virtual void remove_newest() = 0;
  // Called with the edges a variable has just added; may remove values; false on a wipe-out.
  virtual bool after_added(csp::Pruner&, std::span<const DirectedEdge>) { return true; }
  const MapCspModel& model() const { return model_; }

 private:
  const MapCspModel& model_;
  std::uint64_t assigned_ = 0;     // variables whose edges are in (saved, not undone)
  std::uint64_t assignments_ = 0;  // ever, for the progress reports
};

// Property 1 as a propagator (Sec. 4 and 5: "no cycle" on partial assignments). Every fixed
// variable adds the edges it directs to a dynamic topological order (Pearce & Kelly 2006), which
// rejects an edge closing a cycle after searching only the affected region; undoing removes the
// edges in O(1) each. It also prunes, in O(1) per added edge: the shortest cycles of the grid go
// around a unit square, so when the new edge and a second one make a directed path of length 3
// around a square with the other square edge (which the path would close) still undirected, the
// closing direction is forbidden and that edge must take the reverse direction.
class NoCyclePropagator final : public EdgeByEdgePropagator {
 public:
  NoCyclePropagator(const MapCspModel& model, std::vector<csp::Variable> scope,
                    std::span<const Index> initial_order)
      : EdgeByEdgePropagator("no cycle (Property 1)", model, std::move(scope)),
        order_(model.structure(), initial_order) {}

  const DynamicTopologicalOrder& order() const { return order_; }

 private:
  Added add(const DirectedEdge& edge) override {
    if (order_.has_edge(edge.from, edge.to)) return Added::already;
    if (!order_.add_edge(edge.from, edge.to)) return Added::rejected;
    added_edges_.push_back(edge);
    return Added::added;
  }
  void remove_newest() override {
    order_.remove_edge(added_edges_.back().from, added_edges_.back().to);
    added_edges_.pop_back();
  }

  bool after_added(csp::Pruner& pruner, std::span<const DirectedEdge> edges) override {
    for (const DirectedEdge& edge : edges)
      if (!prune_squares_of(pruner, edge)) return false;
    return true;
  }

  // The directed 4-cycles through u -> v run u -> v -> v' -> u' -> u around the squares on
  // either side of the edge (u' and v' the neighbours of u and v on that side). Of the three
  // other edges, two directed along the cycle force the third, if undirected, the other way.
  // The edges are read from the order's direction masks, whose directions are known here.
  bool prune_squares_of(csp::Pruner& pruner, const DirectedEdge& edge) {
    const Structure& s = model().structure();
    const Direction along = direction_between(s, edge.from, edge.to);
    for (const Direction side : {clockwise(along), opposite(clockwise(along))}) {
      const Index u2 = s.neighbour(edge.from, side), v2 = s.neighbour(edge.to, side);
      if (u2 == no_index || v2 == no_index) continue;
      // The rest of the cycle: each edge as its tail and the direction from it to its head.
      const std::array<std::pair<Index, Direction>, 3> rest{
          {{edge.to, side}, {v2, opposite(along)}, {u2, opposite(side)}}};
      int directed = 0, undirected = -1;
      for (int k = 0; k < 3; ++k) {
        const auto [tail, d] = rest[k];
        if (order_.outgoing(tail) & direction_bit(d))
          ++directed;
        else if (!(order_.incoming(tail) & direction_bit(d)))
          undirected = k;
      }
      if (directed == 2 && undirected >= 0) {
        const auto [tail, d] = rest[undirected];
        if (!model().forbid_edge(pruner, tail, s.neighbour(tail, d))) return false;
      }
    }
    return true;
  }

  DynamicTopologicalOrder order_;
  std::vector<DirectedEdge> added_edges_;  // newest last
};

// Property 1 by the faces of the location graph (docs/compilers.md, "sat"; the option "faces"
// of AcyclicityCheck), checking only. Per face it counts the assigned edges, how many of them agree with the
// face's walk, and the rising angles between two assigned consecutive darts; it rejects a face
// that becomes a directed cycle or gets more than k rising angles (k exits).
class FacePropagator final : public EdgeByEdgePropagator {
 public:
  FacePropagator(const MapCspModel& model, std::vector<csp::Variable> scope)
      : EdgeByEdgePropagator("faces (Property 1)", model, std::move(scope)),
        edges_(model.structure()),
        rising_limit_(static_cast<unsigned>(model.structure().exits().size())),
        dart_assigned_(2 * edges_.count(), 0),
        forward_(edges_.count(), 0) {
    const LocationGraphFaces faces(model.structure(), edges_);
    face_of_dart_.resize(2 * edges_.count());
    next_dart_.resize(2 * edges_.count());
    previous_dart_.resize(2 * edges_.count());
    faces_.resize(faces.count());
    for (LocationGraphFaces::Id f = 0; f < faces.count(); ++f) {
      const auto walk = faces.walk(f);
      faces_[f].length = static_cast<std::uint32_t>(walk.size());
      for (std::size_t i = 0; i < walk.size(); ++i) {
        face_of_dart_[walk[i]] = f;
        next_dart_[walk[i]] = walk[(i + 1) % walk.size()];
        previous_dart_[walk[i]] = walk[(i + walk.size() - 1) % walk.size()];
        if (faces.face_on_right_of(reverse(walk[i])) == f) faces_[f].passes_an_edge_twice = true;
      }
    }
  }

 private:
  struct Face {
    std::uint32_t length = 0, assigned = 0, agreeing = 0, rising = 0;
    bool passes_an_edge_twice = false;  // never a directed cycle
  };

  Added add(const DirectedEdge& edge) override {
    const Direction d = direction_between(model().structure(), edge.from, edge.to);
    const LocationEdges::Id e = edges_.toward(edge.from, d);
    if (dart_assigned_[forward_dart(e)]) return Added::already;
    forward_[e] = edges_.first(e) == edge.from;
    if (!assign(e)) {
      unassign(e);
      return Added::rejected;
    }
    assigned_.push_back(e);
    return Added::added;
  }
  void remove_newest() override {
    unassign(assigned_.back());
    assigned_.pop_back();
  }

  bool agrees(Dart d) const { return forward_[edge_of(d)] == ((d & 1u) == 0); }
  // +1 or -1 to the counts of the face of dart d, for d becoming (un)assigned; returns whether
  // the face is still fine.
  bool count(Dart d, int sign) {
    Face& face = faces_[face_of_dart_[d]];
    const bool a = agrees(d);
    const auto step = [sign](std::uint32_t& n) {
      n = static_cast<std::uint32_t>(static_cast<int>(n) + sign);
    };
    step(face.assigned);
    if (a) step(face.agreeing);
    // A rising angle: a disagreeing dart followed by an agreeing one.
    const Dart before = previous_dart_[d], after = next_dart_[d];
    if (dart_assigned_[before] && !agrees(before) && a) step(face.rising);
    if (dart_assigned_[after] && !a && agrees(after)) step(face.rising);
    const bool cycle = !face.passes_an_edge_twice && face.assigned == face.length &&
                       (face.agreeing == face.length || face.agreeing == 0);
    return !cycle && face.rising <= rising_limit_;
  }
  bool assign(LocationEdges::Id e) {
    bool fine = true;
    for (const Dart d : {forward_dart(e), reverse(forward_dart(e))}) {
      fine = count(d, +1) && fine;  // count both darts even after a violation, for the undo
      dart_assigned_[d] = 1;
    }
    return fine;
  }
  void unassign(LocationEdges::Id e) {
    for (const Dart d : {reverse(forward_dart(e)), forward_dart(e)}) {
      dart_assigned_[d] = 0;
      count(d, -1);
    }
  }

  LocationEdges edges_;
  unsigned rising_limit_;
  std::vector<Face> faces_;
  std::vector<LocationGraphFaces::Id> face_of_dart_;
  std::vector<Dart> next_dart_, previous_dart_;
  std::vector<std::uint8_t> dart_assigned_;
  std::vector<std::uint8_t> forward_;        // per edge, while assigned: points east or south
  std::vector<LocationEdges::Id> assigned_;  // newest last
};

}  // namespace

AcyclicityCheck acyclicity_check_named(std::string_view name) {
  if (name.empty() || name == acyclicity_check_names[0]) return AcyclicityCheck::cycle_check;
  if (name == acyclicity_check_names[1]) return AcyclicityCheck::faces;
  throw std::invalid_argument(fmt::format("parameter acyclicity: unknown value '{}' (expected {})",
                                          name, join_names(acyclicity_check_names)));
}

namespace {

std::vector<std::string> as_strings(std::span<const std::string_view> names) {
  return {names.begin(), names.end()};
}

// "KIND-ordering": one of `names`, the first (the paper's) by default.
CompilerOption ordering_option(const std::string& kind, std::span<const std::string_view> names) {
  return {kind + "-ordering",
          "the search's " + kind + " ordering (docs/compilers.md)",
          as_strings(names),
          std::string(names.front()),
          {},
          kind + " ordering"};
}

const CompilerOption& variable_ordering_option() {
  static const CompilerOption option = ordering_option("variable", csp_variable_ordering_names);
  return option;
}

const CompilerOption& value_ordering_option() {
  static const CompilerOption option = ordering_option("value", csp_value_ordering_names);
  return option;
}

const CompilerOption& acyclicity_option() {
  static const CompilerOption option{
      "acyclicity",
      "cycle-check: the paper's incremental cycle check; faces: the sat compiler's face "
      "constraints",
      as_strings(acyclicity_check_names),
      std::string(acyclicity_check_names[0]),
      {},
      {}};
  return option;
}

}  // namespace

const std::vector<CompilerOption>& map_csp_options() {
  static const std::vector<CompilerOption> options{variable_ordering_option(),
                                                   value_ordering_option(), acyclicity_option()};
  return options;
}

AcyclicityCheck chosen_acyclicity_check(const CompileOptions& options) {
  return acyclicity_check_named(option_value(options, acyclicity_option()));
}

MapCspModel::MapCspModel(const Structure& structure, AcyclicityCheck acyclicity,
                         StopCondition* building_limits)
    : structure_(structure),
      acyclicity_(acyclicity),
      start_distance_(start_distances(structure)),
      building_limits_(building_limits) {}

bool MapCspModel::stop_building() {
  if (!building_stopped_ && building_limits_ != nullptr)
    building_stopped_ = building_limits_->should_stop(0);
  return building_stopped_;
}

MapCspModel::~MapCspModel() = default;

void MapCspModel::mark_unbuildable(std::string reason) {
  if (unbuildable_reason_.empty()) unbuildable_reason_ = std::move(reason);
}

bool MapCspModel::check_local_validity() {
  const GridNeighbours grid(structure_);
  for (Index v = 0; v < structure_.cell_count(); ++v) {
    if (!structure_.is_location(v)) continue;
    const Neighbourhood here = neighbourhood(grid, v);
    if (locally_valid_choices(here).empty()) {
      mark_unbuildable(explain_no_valid_choice(structure_, v, here));
      return false;
    }
  }
  return true;
}

void MapCspModel::add_shared_constraints() {
  if (stop_building()) return;
  std::vector<csp::Variable> scope(model_.variable_count());
  for (std::uint32_t k = 0; k < scope.size(); ++k) scope[k] = csp::Variable{k};
  // Start with the locations by distance from the start, so that edges pointing away from the
  // start (the paper's first values) are forward in the order and cost O(1) to add.
  std::vector<Index> initial_order;
  initial_order.reserve(structure_.location_count());
  for (Index i = 0; i < structure_.cell_count(); ++i)
    if (structure_.is_location(i)) initial_order.push_back(i);
  std::stable_sort(initial_order.begin(), initial_order.end(),
                   [&](Index a, Index b) { return start_distance_[a] < start_distance_[b]; });
  bool cycle_check = true;
  if (acyclicity_ == AcyclicityCheck::faces) {
    model_.add_propagator(std::make_unique<FacePropagator>(*this, scope));
    // The faces are all of Property 1 only with the start and the exits on the outer face.
    const LocationEdges edges(structure_);
    const LocationGraphFaces faces(structure_, edges);
    cycle_check = !on_outer_face(faces, structure_.start());
    for (const Index e : structure_.exits()) cycle_check |= !on_outer_face(faces, e);
  }
  if (cycle_check) {
    auto& no_cycle = static_cast<NoCyclePropagator&>(model_.add_propagator(
        std::make_unique<NoCyclePropagator>(*this, std::move(scope), initial_order)));
    topological_order_ = &no_cycle.order();
  }
  // Properties 3 and 4 (Sec. 4: the global constraint). With the propagators they already
  // follow (fact 4 of docs/compilers.md), but a location without any edge is seen by none.
  model_.add_global("Properties 3 and 4 (reachability)", [this](const csp::DomainView& domains) {
    return properties_3_and_4_hold(structure_, outgoing_directions(domains));
  });
}

unsigned MapCspModel::edges_toward_start(csp::Variable x, csp::Value v) const {
  std::array<DirectedEdge, 4> edges;
  const std::size_t count = directed_edges(x, v, edges);
  unsigned toward = 0;
  for (std::size_t k = 0; k < count; ++k)
    if (start_distance_[edges[k].from] > start_distance_[edges[k].to]) ++toward;
  return toward;
}

std::vector<DirectionMask> MapCspModel::outgoing_directions(const csp::DomainView& domains) const {
  std::vector<DirectionMask> outgoing(structure_.cell_count(), 0);
  std::array<DirectedEdge, 4> edges;
  for (std::uint32_t k = 0; k < model_.variable_count(); ++k) {
    const csp::Variable x{k};
    const std::size_t count = directed_edges(x, domains.value(x), edges);
    for (std::size_t e = 0; e < count; ++e)
      outgoing[edges[e].from] |=
          direction_bit(direction_between(structure_, edges[e].from, edges[e].to));
  }
  return outgoing;
}

Map MapCspModel::map_of(const csp::Solution& solution) const {
  Map map(structure_);
  std::array<DirectedEdge, 4> edges;
  for (std::uint32_t k = 0; k < solution.size(); ++k) {
    const std::size_t count = directed_edges(csp::Variable{k}, solution[k], edges);
    for (std::size_t e = 0; e < count; ++e) map.set_edge(edges[e].from, edges[e].to);
  }
  return map;
}

// ---- The paper's orderings ----

namespace {

// The paper's variable ordering (see csp_variable_ordering_names): a static key, so the engine's
// incremental interface reduces to a cursor over the variables sorted by (key, index). Every
// variable ranked below the cursor is fixed; unfixing one moves the cursor back to it. Amortised
// O(1) per event, no scan of all variables.
class ClosestToStartOrdering final : public csp::VariableOrdering {
 public:
  explicit ClosestToStartOrdering(const MapCspModel& model) {
    const std::uint32_t count = static_cast<std::uint32_t>(model.csp_model().variable_count());
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(count);
    for (std::uint32_t k = 0; k < count; ++k)
      keyed[k] = {model.closeness_to_start(csp::Variable{k}), k};
    std::sort(keyed.begin(), keyed.end());
    by_rank_.resize(count);
    rank_.resize(count);
    for (std::uint32_t r = 0; r < count; ++r) {
      by_rank_[r] = keyed[r].second;
      rank_[keyed[r].second] = r;
    }
  }
  void start(const csp::DomainView&) override { cursor_ = 0; }
  void domain_size_changed(const csp::DomainView&, csp::Variable x, std::uint32_t old_size,
                           std::uint32_t new_size) override {
    if (old_size < 2 && new_size >= 2 && rank_[x.index] < cursor_) cursor_ = rank_[x.index];
  }
  csp::Variable select(const csp::DomainView& domains) override {
    while (domains.size(csp::Variable{by_rank_[cursor_]}) < 2) ++cursor_;
    return csp::Variable{by_rank_[cursor_]};
  }

 private:
  std::vector<std::uint32_t> by_rank_;  // variable indices, closest to the start first
  std::vector<std::uint32_t> rank_;     // per variable
  std::uint32_t cursor_ = 0;
};

// The paper's value ordering: values directing fewer edges toward the start first, ties by the
// smaller value (an insertion sort: at most 16 values).
class AwayFromStartValues final : public csp::ValueOrdering {
 public:
  explicit AwayFromStartValues(const MapCspModel& model) : model_(model) {}
  void order(const csp::DomainView&, csp::Variable x, std::span<csp::Value> values) override {
    const auto key = [&](csp::Value v) { return model_.edges_toward_start(x, v); };
    for (std::size_t k = 1; k < values.size(); ++k) {
      const csp::Value v = values[k];
      const unsigned v_key = key(v);
      std::size_t j = k;
      for (; j > 0 && key(values[j - 1]) > v_key; --j) values[j] = values[j - 1];
      values[j] = v;
    }
  }

 private:
  const MapCspModel& model_;
};

// The engine's orderings in the order of csp_variable_ordering_names / csp_value_ordering_names;
// `custom` is the paper's (ClosestToStartOrdering, AwayFromStartValues).
constexpr std::array<csp::VariableOrder, csp_variable_ordering_names.size()> variable_orders{
    csp::VariableOrder::custom, csp::VariableOrder::input, csp::VariableOrder::smallest_domain,
    csp::VariableOrder::domain_over_degree};
constexpr std::array<csp::ValueOrder, csp_value_ordering_names.size()> value_orders{
    csp::ValueOrder::custom, csp::ValueOrder::ascending, csp::ValueOrder::descending,
    csp::ValueOrder::least_constraining};

// The order named `name` (empty: the first, the paper's).
// The names were checked by run_compiler against the option's values, which are `names`.
template <class Order, std::size_t count>
Order order_named(std::string_view name, const std::array<std::string_view, count>& names,
                  const std::array<Order, count>& orders) {
  for (std::size_t k = 0; k < count; ++k)
    if (names[k] == name) return orders[k];
  throw std::invalid_argument(
      fmt::format("unknown ordering '{}' for the CSP compilers; expected "
                  "one of: {}",
                  name, join_names(names)));
}

void add_statistics(const MapCspModel& model, const csp::Statistics& search,
                    CompileStatistics& statistics) {
  statistics.nodes = search.nodes;
  statistics.failures = search.failures;
  const auto add = [&](const char* key, double value) {
    statistics.extra.emplace_back(key, value);
  };
  add("variables", static_cast<double>(model.csp_model().variable_count()));
  add("binary_constraints", static_cast<double>(model.csp_model().binary_constraints().size()));
  add("backtracks", static_cast<double>(search.backtracks));
  add("revisions", static_cast<double>(search.revisions));
  add("constraint_checks", static_cast<double>(search.constraint_checks));
  add("max_depth", static_cast<double>(search.max_depth));
  add("search_seconds", search.seconds);
  if (const DynamicTopologicalOrder* order = model.cycle_check()) {
    add("cycle_check_searches", static_cast<double>(order->reorderings()));
    add("cycle_check_vertices", static_cast<double>(order->visited_vertices()));
  }
}

}  // namespace

CompileResult solve_map_csp(MapCspModel& model, const CompileOptions& options, StopCondition& clock,
                            std::string_view compiler_label) {
  csp::SolveOptions solve;
  solve.variable_order = order_named(option_value(options, variable_ordering_option()),
                                     csp_variable_ordering_names, variable_orders);
  solve.value_order = order_named(option_value(options, value_ordering_option()),
                                  csp_value_ordering_names, value_orders);
  CompileResult result;
  if (model.building_stopped()) {
    result.reason = fmt::format("{}: {} while building the model", compiler_label, clock.reason());
    return result;
  }
  if (!model.unbuildable_reason().empty()) {
    result.status = CompileStatus::unbuildable;
    result.reason = fmt::format("{}: {}", compiler_label, model.unbuildable_reason());
    return result;
  }
  ClosestToStartOrdering closest_to_start(model);
  AwayFromStartValues away_from_start(model);
  // Sec. 4: Property 2 by forward checking (the "row rule"); plain backtracking over the values.
  solve.propagation = csp::Propagation::forward_checking;
  solve.branching = csp::Branching::d_way;
  solve.custom_variable_ordering = &closest_to_start;
  solve.custom_value_ordering = &away_from_start;
  solve.limits.solutions = 1;
  solve.stored_solutions = 1;
  if (options.node_limit != 0) solve.limits.nodes = options.node_limit;
  solve.cancel = options.cancel;
  // The memory limit (the engine knows time, nodes and cancellation itself).
  if (options.memory_limit_kb != 0)
    solve.should_stop = [&clock] { return clock.should_stop_now(0); };
  model.set_progress(options.progress ? &clock : nullptr);

  csp::Solver solver(model.csp_model());
  // The time limit covers building the model and the solver too.
  if (options.time_limit_seconds > 0) solve.limits.seconds = clock.remaining_seconds();
  const csp::SolveResult outcome = solver.solve(solve);
  model.set_progress(nullptr);
  add_statistics(model, outcome.statistics, result.statistics);

  const std::string effort =
      fmt::format("{} nodes, {} failures", outcome.statistics.nodes, outcome.statistics.failures);
  switch (outcome.status) {
    case csp::SearchStatus::solution_limit:
      result.status = CompileStatus::map;
      result.map = model.map_of(outcome.solutions.front());
      break;
    case csp::SearchStatus::exhausted:
      result.status = CompileStatus::unbuildable;
      result.reason =
          fmt::format("exhaustive search ({}): no assignment of {} satisfies Properties 1-5 ({})",
                      compiler_label, model.search_space(), effort);
      break;
    case csp::SearchStatus::node_limit:
      result.reason = fmt::format("{}: node limit of {} reached before the search ended ({})",
                                  compiler_label, options.node_limit, effort);
      break;
    case csp::SearchStatus::time_limit:
      result.reason = fmt::format(
          "{}: time limit of {} s reached {} ({})", compiler_label, options.time_limit_seconds,
          outcome.statistics.nodes == 0 ? "while building the solver" : "before the search ended",
          effort);
      break;
    case csp::SearchStatus::cancelled:
      result.reason = fmt::format("{}: cancelled ({})", compiler_label, effort);
      break;
    case csp::SearchStatus::stopped_by_callback:
      result.reason = fmt::format("{}: {} before the search ended ({})", compiler_label,
                                  clock.reason(), effort);
      break;
  }
  return result;
}

}  // namespace termes
