// What the two CSP models of a map share: Edge-CSP (Sec. 4, termes/compilers/csp_models/edge_csp.hpp) and
// Location-CSP (Sec. 5, termes/compilers/csp_models/location_csp.hpp) differ only in their variables, domains and
// binary constraints. Everything else is here, written once:
//  * the local conditions at one location (Property 2 and the sink/source condition of fact 4 in docs/compilers.md),
//    from which Edge-CSP builds its binary and partial constraints and Location-CSP its domains;
//  * the "no cycle" propagator (Property 1), incremental through a dynamic topological order
//    (Pearce & Kelly 2006; termes/compilers/csp_models/dynamic_topological_order.hpp), which also forbids the edge
//    that would close a directed cycle around a unit square;
//  * the global constraint "Properties 3 and 4" on complete assignments;
//  * the paper's orderings (next variable closest to the start, values pointing away from the
//    start first) and the names by which CompileOptions selects them or the engine's generic
//    ones;
//  * running the search and turning its outcome into a CompileResult.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "csp/csp.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/compilers/csp_models/dynamic_topological_order.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

// Variable orderings of both CSP compilers, selected by their option "variable-ordering":
//  "closest-to-start"   (default, the paper's, Sec. 4) the unfixed variable closest to the start:
//                       smallest breadth-first distance over the 4-adjacency of locations
//                       (Edge-CSP: sum of the distances of the two endpoints; Location-CSP: the
//                       location's distance); ties by the lower variable index. The closest
//                       unfixed variable is always adjacent to an assigned one (its neighbour on
//                       a shortest path to the start is closer, hence assigned), which is the
//                       paper's "adjacent to the already assigned edges" condition.
//  "input"              the engine's csp::VariableOrder::input (declaration order: row-major).
//  "smallest-domain"    csp::VariableOrder::smallest_domain (MRV, ties by lower index).
//  "domain-over-degree" csp::VariableOrder::domain_over_degree (dom/deg, ties by lower index).
inline constexpr std::array<std::string_view, 4> csp_variable_ordering_names{
    "closest-to-start", "input", "smallest-domain", "domain-over-degree"};
// Value orderings, selected by the option "value-ordering":
//  "away-from-start"    (default, the paper's) first the values directing the fewest edges toward
//                       the start (from a location to a neighbour with smaller distance); ties
//                       by the smaller value.
//  "ascending", "descending", "least-constraining"   the engine's csp::ValueOrder of that name.
// Values: Edge-CSP 0 = from the west/north endpoint to the east/south one, 1 = the reverse;
// Location-CSP the set of outgoing directions as bits (1 << Direction).
inline constexpr std::array<std::string_view, 4> csp_value_ordering_names{
    "away-from-start", "ascending", "descending", "least-constraining"};
// "a, b, c" for help texts and error messages.
std::string join_names(std::span<const std::string_view> names);

// ---- Local conditions at one location (given its Neighbourhood, termes/model/grid.hpp) ----

// Property 2: inputs from both west and east, or from both north and south.
constexpr bool has_opposing_inputs(DirectionMask incoming) {
  const auto both = [&](Direction a, Direction b) {
    return (incoming & direction_bit(a)) && (incoming & direction_bit(b));
  };
  return both(Direction::west, Direction::east) || both(Direction::north, Direction::south);
}

// The sink/source condition (fact 4 of docs/compilers.md): a location other than the start needs a traversable
// incoming edge, one other than an exit a traversable outgoing edge. Given the directions whose
// edge can (still) be incoming and outgoing, true iff the condition can still be met.
bool sink_source_satisfiable(const Neighbourhood& location, DirectionMask can_be_incoming,
                             DirectionMask can_be_outgoing);

// Whether `outgoing` (the other edges pointing in) is a valid choice at this location alone:
// Property 2, the sink/source condition, and Property 5 (the start all out, an exit all in).
// Location-CSP's domains are the valid choices; both models refuse a location without any
// before searching (Edge-CSP would otherwise only notice once every edge there is assigned).
bool locally_valid(const Neighbourhood& location, DirectionMask outgoing);
// The locally valid choices at a location, ascending.
std::vector<DirectionMask> locally_valid_choices(const Neighbourhood& location);
// Why a location has no locally valid choice, naming it, as precisely as the cheap cases allow.
std::string explain_no_valid_choice(const Structure& structure, Index location,
                                    const Neighbourhood& here);

// Breadth-first distance from the start over the 4-adjacency of locations, per cell (no_index
// for cells without a location). Locations not connected to the start get distances after all
// connected ones, from a breadth-first search of their own component (lowest index first), so
// that "away from the start" stays defined there too.
std::vector<std::uint32_t> start_distances(const Structure& structure);

// ---- The shared model ----

// How the models state Property 1 (parameter "acyclicity" of both CSP compilers):
//  cycle_check  (default, the paper's) the incremental cycle check of a dynamic topological order;
//  faces        the face constraints of the sat compiler (docs/compilers.md, "sat"), as one
//               propagator that only checks: a face of the location graph whose edges are all assigned
//               must not be a directed cycle, and no face may have more than k rising angles
//               (k exits) among its assigned edges. With the start and the exits on the outer
//               face this is all of Property 1; otherwise the cycle check is kept as well.
enum class AcyclicityCheck { cycle_check, faces };
inline constexpr std::array<std::string_view, 2> acyclicity_check_names{"cycle-check", "faces"};
// The check named `name` (empty: cycle_check); throws std::invalid_argument for others.
AcyclicityCheck acyclicity_check_named(std::string_view name);
// The check chosen by the option "acyclicity" (map_csp_options).
AcyclicityCheck chosen_acyclicity_check(const CompileOptions& options);

struct DirectedEdge {
  Index from = no_index;
  Index to = no_index;
};

// A CSP model whose solutions are valid maps. The derived model declares the variables, domains
// and binary constraints, then calls add_shared_constraints(). Not copyable or movable: its
// constraints point back to it. The structure must outlive it.
class MapCspModel {
 public:
  // `building_limits`, if given, is asked while the model is built (10^6 locations take about a
  // second); once it says stop, the rest is skipped and building_stopped() is true.
  explicit MapCspModel(const Structure& structure,
                       AcyclicityCheck acyclicity = AcyclicityCheck::cycle_check,
                       StopCondition* building_limits = nullptr);
  virtual ~MapCspModel();
  MapCspModel(const MapCspModel&) = delete;
  MapCspModel& operator=(const MapCspModel&) = delete;

  const Structure& structure() const { return structure_; }
  csp::Model& csp_model() { return model_; }
  const csp::Model& csp_model() const { return model_; }
  const std::vector<std::uint32_t>& start_distance() const { return start_distance_; }

  // Non-empty when building the model already showed that no map exists (a location without a
  // locally valid choice, or two neighbouring exits): why, naming the location(s).
  const std::string& unbuildable_reason() const { return unbuildable_reason_; }
  // True if the building limits stopped the building: the model is incomplete.
  bool building_stopped() const { return building_stopped_; }

  // The edges whose direction x = v decides: Edge-CSP one, Location-CSP those of the location.
  virtual std::size_t directed_edges(csp::Variable x, csp::Value v,
                                     std::array<DirectedEdge, 4>& edges) const = 0;
  // Removes the values that would direct the edge from -> to (4-adjacent locations); false on a
  // wipe-out. The no-cycle propagator forbids with it the edge that would close a cycle.
  virtual bool forbid_edge(csp::Pruner& pruner, Index from, Index to) const = 0;
  // Key of the paper's variable ordering: smaller is closer to the start.
  virtual std::uint64_t closeness_to_start(csp::Variable x) const = 0;
  // What a complete assignment chooses, for messages: e.g. "directions to the 12 edges".
  virtual std::string search_space() const = 0;

  // How many of the edges decided by x = v point toward the start (key of the value ordering).
  unsigned edges_toward_start(csp::Variable x, csp::Value v) const;
  // The outgoing directions of every cell under a complete assignment.
  std::vector<DirectionMask> outgoing_directions(const csp::DomainView& domains) const;
  // The map of a solution of the model.
  Map map_of(const csp::Solution& solution) const;

  AcyclicityCheck acyclicity() const { return acyclicity_; }
  // The incremental cycle check (set up by add_shared_constraints), for statistics; null when
  // the face constraints alone state Property 1.
  const DynamicTopologicalOrder* cycle_check() const { return topological_order_; }
  // Progress reports during the search go here (may be null).
  void set_progress(StopCondition* progress) { progress_ = progress; }
  StopCondition* progress() const { return progress_; }

 protected:
  // Asks the building limits (cheap: see StopCondition::should_stop); true once they say stop.
  bool stop_building();
  // Records that no map exists, with the reason (see unbuildable_reason).
  void mark_unbuildable(std::string reason);
  // Marks the model unbuildable if some location has no locally valid choice; returns whether
  // every location has one.
  bool check_local_validity();
  // Adds the "no cycle" propagator (or the face constraints) and the global "Properties 3 and
  // 4" constraint over every variable declared so far.
  void add_shared_constraints();

 private:
  const Structure& structure_;
  AcyclicityCheck acyclicity_;
  std::vector<std::uint32_t> start_distance_;
  csp::Model model_;
  std::string unbuildable_reason_;
  const DynamicTopologicalOrder* topological_order_ = nullptr;
  StopCondition* progress_ = nullptr;
  StopCondition* building_limits_ = nullptr;
  bool building_stopped_ = false;
};

// Properties 3 and 4 on a complete orientation given by the outgoing directions of every cell:
// the start reaches every location and every location reaches an exit, along traversable edges.
bool properties_3_and_4_hold(const Structure& structure, std::span<const DirectionMask> outgoing);

// The options both CSP compilers declare: "variable-ordering", "value-ordering" (the names
// above, the first by default) and "acyclicity" (acyclicity_check_names).
const std::vector<CompilerOption>& map_csp_options();

// Runs the search on a model (forward checking, one child per value, orderings chosen by the
// options "variable-ordering" and "value-ordering" of map_csp_options; limits, cancellation and
// progress from options) and reports a map, "unbuildable" when the search space is exhausted
// (with the reason), or "undecided" when a limit stopped it. `clock` was started before the
// model was built: the time limit covers both. `compiler_label` names the model in reasons,
// e.g. "Edge-CSP (Sec. 4)".
// The option values were checked by run_compiler (check_options).
CompileResult solve_map_csp(MapCspModel& model, const CompileOptions& options, StopCondition& clock,
                            std::string_view compiler_label);

// A complete compiler building a `Model` (EdgeCspModel or LocationCspModel) for each structure
// and solving it with solve_map_csp.
template <class Model>
class MapCspCompiler final : public Compiler {
 public:
  // `label` names the model in reasons, e.g. "Edge-CSP (Sec. 4)".
  MapCspCompiler(std::string name, std::string description, std::string label)
      : name_(std::move(name)), description_(std::move(description)), label_(std::move(label)) {}
  std::string name() const override { return name_; }
  std::string description() const override { return description_; }
  bool is_complete() const override { return true; }
  const std::vector<CompilerOption>& declared_options() const override { return map_csp_options(); }
  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    StopCondition clock(options);  // started before the model is built: the limit covers it
    Model model(structure, chosen_acyclicity_check(options), &clock);
    return solve_map_csp(model, options, clock, label_);
  }

 private:
  std::string name_, description_, label_;
};

}  // namespace termes
