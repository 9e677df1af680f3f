#include "termes/compilers/exact/sat_compiler.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/compilers/exact/certificates.hpp"
#include "termes/compilers/exact/map_sat_encoding.hpp"
#include "termes/compilers/exact/sat_solver.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/validator.hpp"

namespace termes {

const std::vector<CompilerOption>& sat_options() {
  static const std::vector<CompilerOption> options{
      {"phases",
       "the value tried first per edge",
       {"away-from-start", "hints", "none"},
       "away-from-start",
       {},
       {}},
      {"implied",
       "implied constraints per face",
       {"switches", "both-ways", "large-faces", "traversable-faces", "none"},
       "switches",
       {},
       {}},
      {"blocks", "no directed eight-cycle around any inner location", {"off", "on"}, "off", {}, {}},
      {"rectangles",
       "one exit: no corner of a rectangle from the start sends both side edges back; "
       "deferred: added once 1000 conflicts have not decided",
       {"deferred", "at-once", "off"},
       "deferred",
       {},
       {}},
      // "sat" (CaDiCaL always in its stable mode): on terrain with few holes it cut the slowest
      // of 90 structures at 200 x 200 from 1.8 s to 0.8 s and changed nothing elsewhere
      // (docs/results.md).
      {"configuration",
       "CaDiCaL's configuration",
       {"default", "plain", "sat", "unsat"},
       "sat",
       {},
       {}},
      // CaDiCaL alone knows its option names: apply_cadical_options checks them.
      {"cadical",
       "comma-separated CaDiCaL options NAME=VALUE, e.g. elim=0,probe=0",
       {},
       "",
       {},
       {}},
      {"explain-seconds",
       "seconds for shrinking the reason of 'unbuildable' to a small set of conflicting "
       "locations; 0: no shrinking; auto: 1 s or twice the decision's time, whichever is "
       "longer",
       {},
       "auto",
       seconds_or_auto,
       {}}};
  return options;
}

namespace {

// The value of one of sat_options, by name.
std::string_view sat_option(const CompileOptions& options, std::string_view name) {
  const auto& declared = sat_options();
  const auto named = [&](const CompilerOption& o) { return o.name == name; };
  return option_value(options, *std::find_if(declared.begin(), declared.end(), named));
}

void apply_cadical_options(SatSolver& solver, const std::string& list) {
  std::size_t begin = 0;
  while (begin < list.size()) {
    std::size_t end = list.find(',', begin);
    if (end == std::string::npos) end = list.size();
    const std::string item = list.substr(begin, end - begin);
    const std::size_t equals = item.find('=');
    bool ok = equals != std::string::npos && equals > 0;
    int value = 0;
    if (ok) {
      try {
        std::size_t used = 0;
        value = std::stoi(item.substr(equals + 1), &used);
        ok = used == item.size() - equals - 1;
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || !solver.set_option(item.substr(0, equals), value))
      throw std::invalid_argument(
          fmt::format("parameter cadical: '{}' is not a CaDiCaL option as NAME=INTEGER", item));
    begin = end + 1;
  }
}

// Breadth-first distances along traversable steps from the given sources (max where unreached).
std::vector<std::uint32_t> traversable_distances(const Structure& s,
                                                 std::span<const Index> sources) {
  return breadth_first_distances(traversable_graph(s), sources);
}

void set_hint_phases(const Structure& s, const MapSatEncoding& encoding, SatSolver& solver,
                     std::span<const Index> removal_order) {
  constexpr std::uint32_t unremoved = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> rank(s.cell_count(), unremoved);
  for (std::uint32_t k = 0; k < removal_order.size(); ++k) rank[removal_order[k]] = k;
  for (LocationEdges::Id e = 0; e < encoding.edges().count(); ++e) {
    const Index a = encoding.edges().first(e), b = encoding.edges().second(e);
    if (rank[a] == unremoved && rank[b] == unremoved) continue;
    // Edges point from the later removed (or unremoved) to the earlier removed.
    solver.set_phase(rank[a] > rank[b] ? encoding.points(a, b) : encoding.points(b, a));
  }
}

MapSatEncodingOptions encoding_options(const CompileOptions& options) {
  const std::string_view implied = sat_option(options, "implied");
  MapSatEncodingOptions encoding;
  encoding.face_switches = implied != "none";
  encoding.face_switches_on_squares = implied != "large-faces";
  encoding.traversable_faces = implied == "traversable-faces";
  encoding.block_cycles = sat_option(options, "blocks") == "on";
  const std::string_view rectangles = sat_option(options, "rectangles");
  encoding.start_rectangles = rectangles != "off";
  encoding.defer_rectangles = rectangles == "deferred";
  encoding.face_switches_both_ways = implied == "both-ways";
  return encoding;
}

class SatCompiler final : public Compiler {
 public:
  std::string name() const override { return "sat"; }
  std::string description() const override {
    return "the face encoding of Properties 1-5 on the CDCL solver CaDiCaL, lazy cycle cuts "
           "where the start or an exit is inside; complete";
  }
  bool is_complete() const override { return true; }
  const std::vector<CompilerOption>& declared_options() const override { return sat_options(); }
  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    StopCondition clock(options);
    return compile_with_face_encoding(structure, options, clock);
  }
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

// "Away from the start": every edge first tried pointing up the potential d_start - d_exit, so
// that on level ground the first guess is already a valid map. Ties (and steep edges between
// equally placed ends) are left to the solver.
void set_away_from_start_phases(const Structure& s, const MapSatEncoding& encoding,
                                SatSolver& solver) {
  const Index start = s.start();
  const auto from_start = traversable_distances(s, std::span<const Index>(&start, 1));
  const auto to_exit = traversable_distances(s, s.exits());
  const auto potential = [&](Index v) {
    return static_cast<std::int64_t>(from_start[v]) - static_cast<std::int64_t>(to_exit[v]);
  };
  for (LocationEdges::Id e = 0; e < encoding.edges().count(); ++e) {
    const Index a = encoding.edges().first(e), b = encoding.edges().second(e);
    if (potential(a) < potential(b))
      solver.set_phase(encoding.points(a, b));
    else if (potential(b) < potential(a))
      solver.set_phase(encoding.points(b, a));
  }
}

// The first directed cycle of a map whose local conditions hold, or nothing if it is acyclic.
std::optional<std::vector<Index>> find_directed_cycle(const Structure& s, const Map& map) {
  ValidationOptions just_one;
  just_one.max_listed_per_property = 1;
  const ValidationReport report = validate_map(s, map, just_one);
  for (const Violation& v : report.violations)
    if (v.property == Property::acyclic) {
      std::vector<Index> cycle;
      for (const Cell c : v.locations) cycle.push_back(s.index(c));
      return cycle;
    }
  return std::nullopt;
}

CompileResult compile_with_face_encoding(const Structure& structure, const CompileOptions& options,
                                         StopCondition& clock, const SatHints& hints) {
  CompileResult result;
  // The faces assume a connected location graph; without traversable connectivity from the
  // start there is no map anyway, and the certificate says where.
  if (const auto certificate = check_connected(structure)) {
    result.status = CompileStatus::unbuildable;
    result.reason = certificate->reason;
    result.highlighted = certificate->locations;
    result.statistics.extra.emplace_back("decided_by_certificate", 1);
    return result;
  }
  const std::string_view phases = sat_option(options, "phases");
  const auto encode_begin = std::chrono::steady_clock::now();
  clock.report("encoding", 0, 0);
  MapSatEncoding encoding(structure, encoding_options(options));
  // Owned through a pointer so that it can be freed before an explanation builds its own.
  auto solver = std::make_unique<SatSolver>(&clock);
  solver->configure(std::string(sat_option(options, "configuration")));
  // The seed of CaDiCaL's random choices (its random walks when it rephases): seed S is
  // CaDiCaL's seed S - 1, so that the default seed 1 is CaDiCaL's own default 0.
  solver->set_option("seed", static_cast<int>((options.seed - 1) % (std::uint64_t{1} << 31)));
  // CaDiCaL's first clause-database reduction comes after 300 conflicts; it ends in a garbage
  // collection of the whole formula that briefly holds the clause list twice (at 10^6 locations
  // 110 MB, which made terrain peak at 1.016 KiB per location). The learned clauses of these
  // formulas are few and short next to their millions of original ones, so reducing later costs
  // nothing: with 3000 the terrain of docs/results.md is decided faster and within 0.89 KiB.
  solver->set_option("reduceint", 3000);
  apply_cadical_options(*solver, std::string(sat_option(options, "cadical")));
  solver->reserve(encoding.variable_count());
  if (!encoding.write(*solver, &clock)) {
    result.status = CompileStatus::undecided;
    result.reason = clock.reason() + " while writing the SAT encoding";
    return result;
  }
  // After the clauses: CaDiCaL forgets the phases of variables that no clause has used yet.
  if (phases == "away-from-start" || (phases == "hints" && hints.removal_order.empty()))
    set_away_from_start_phases(structure, encoding, *solver);
  if (phases == "hints") set_hint_phases(structure, encoding, *solver, hints.removal_order);
  encoding.release_edges();
  const double encode_seconds = seconds_since(encode_begin);
  const std::uint64_t encoded_peak_rss_kb = peak_rss_kb();

  const auto solve_begin = std::chrono::steady_clock::now();
  std::uint64_t cuts = 0;
  SatSolver::Outcome outcome;
  // The rectangle clauses cost memory (one binary clause per location on open ground, 25%
  // more at 10^6 locations) and are only needed where the solver does not find a map at once:
  // they are added, between solves, once this many conflicts have not decided.
  constexpr std::uint64_t rectangles_after_conflicts = 1000;
  bool rectangles_pending = encoding.rectangles_deferred();
  std::uint64_t rectangle_clauses = 0;
  for (;;) {
    if (rectangles_pending) {
      if (solver->conflicts() >= rectangles_after_conflicts) {
        encoding.restore_edges();
        rectangle_clauses = encoding.write_rectangles(*solver);
        encoding.release_edges();
        rectangles_pending = false;
      } else {
        solver->limit_next_solve(
            static_cast<int>(rectangles_after_conflicts - solver->conflicts()));
      }
    }
    outcome = solver->solve();
    if (outcome == SatSolver::Outcome::stopped && rectangles_pending &&
        !clock.should_stop_now(solver->conflicts()))
      continue;  // the conflict budget before the rectangles ran out
    if (outcome != SatSolver::Outcome::satisfiable) break;
    Map map = encoding.decode([&](Literal l) { return solver->value(l); });
    if (!encoding.roles_on_outer_face())
      if (const auto cycle = find_directed_cycle(structure, map)) {
        encoding.restore_edges();
        solver->add_clause(encoding.cycle_cut(*cycle));
        ++cuts;
        continue;
      }
    result.status = CompileStatus::map;
    result.map = std::move(map);
    break;
  }
  const double solve_seconds = seconds_since(solve_begin);
  auto& stats = result.statistics;
  stats.nodes = solver->conflicts();
  stats.failures = solver->conflicts();
  stats.extra = {{"variables", encoding.variable_count()},
                 {"clauses", static_cast<double>(encoding.clause_count())},
                 {"faces", static_cast<double>(encoding.face_count())},
                 {"conflicts", static_cast<double>(solver->conflicts())},
                 {"cycle_cuts", static_cast<double>(cuts)},
                 {"rectangle_clauses", static_cast<double>(rectangle_clauses)},
                 {"encode_seconds", encode_seconds},
                 {"encoded_peak_rss_kb", static_cast<double>(encoded_peak_rss_kb)},
                 {"solve_seconds", solve_seconds}};
  if (outcome == SatSolver::Outcome::stopped) {
    result.status = CompileStatus::undecided;
    result.reason = fmt::format(
        "{} while the SAT solver searched ({} variables, {} clauses, {} conflicts)", clock.reason(),
        encoding.variable_count(), encoding.clause_count(), solver->conflicts());
    return result;
  }
  if (outcome == SatSolver::Outcome::unsatisfiable) {
    result.status = CompileStatus::unbuildable;
    result.reason = fmt::format(
        "no map exists: the face encoding of Properties 1-5 ({} variables, {} clauses{}) is "
        "unsatisfiable (CaDiCaL, {} conflicts)",
        encoding.variable_count(), encoding.clause_count(),
        cuts ? fmt::format(", {} cycle cuts", cuts) : "", solver->conflicts());
    stats.extra.emplace_back("decided_by_sat", 1);
    // The explanation's solver, with a selector per location, needs more memory than this
    // one (at 10^6 locations about 1.4 times): free this one first.
    solver.reset();
    // Checked by run_compiler (seconds_or_auto). By default the explanation gets time in
    // proportion to the decision, so that a verdict of milliseconds is not reported after
    // seconds of shrinking.
    const std::string_view asked = sat_option(options, "explain-seconds");
    const double explain_seconds = asked == "auto" ? std::max(1.0, 2 * clock.elapsed_seconds())
                                                   : std::stod(std::string(asked));
    if (explain_seconds > 0) {
      CompileOptions budget = options;
      budget.time_limit_seconds = explain_seconds;
      if (options.time_limit_seconds > 0)
        budget.time_limit_seconds = std::min(budget.time_limit_seconds,
                                             options.time_limit_seconds - clock.elapsed_seconds());
      budget.node_limit = 0;
      budget.progress = options.progress;
      const auto explain_begin = std::chrono::steady_clock::now();
      if (budget.time_limit_seconds > 0) {
        if (const auto conflict = find_conflicting_locations(structure, budget)) {
          result.reason += "\n" + describe(structure, *conflict);
          result.highlighted = conflict->locations;
          stats.extra.emplace_back("conflict_locations",
                                   static_cast<double>(conflict->locations.size()));
          stats.extra.emplace_back("conflict_proved_minimal", conflict->proved_minimal ? 1 : 0);
          stats.extra.emplace_back("explain_solver_calls",
                                   static_cast<double>(conflict->solver_calls));
        } else {
          result.reason +=
              fmt::format("\n(no smaller set of conflicting locations was found within {:.3g} s)",
                          budget.time_limit_seconds);
        }
      }
      stats.explanation_seconds = seconds_since(explain_begin);
      stats.extra.emplace_back("explain_seconds", stats.explanation_seconds);
    }
    return result;
  }
  stats.extra.emplace_back("decided_by_sat", 1);
  return result;
}

namespace {

// The local conditions of a chosen set of locations, guarded by selectors, with the faces'
// cycle clauses (true of every acyclic orientation) and lazy cycle cuts: the solver behind both
// the core extraction and local_conditions_satisfiable.
class SubsetSolver {
 public:
  SubsetSolver(const Structure& s, StopCondition& stop)
      : structure_(s), stop_(stop), encoding_(s, selector_options()), solver_(&stop, "explaining") {
    solver_.reserve(encoding_.variable_count());
    encoding_.write(solver_);
  }

  // stopped: the StopCondition said so; unknown: the query's own budget ran out.
  enum class Verdict { satisfiable, unsatisfiable, stopped, unknown };
  // On unsatisfiable, `core` receives a subset of `locations` that is unsatisfiable too. With a
  // budget, each solve gets at most that many conflicts and at most 5000 cycle cuts are tried.
  // With `acyclic_models`, satisfiable means "by an acyclic orientation" (models are cut until
  // one is acyclic); without, any model of the clauses counts, which is weaker than acyclicity,
  // so only the verdict unsatisfiable is then a proof.
  Verdict solve(std::span<const Index> locations, std::vector<Index>* core = nullptr,
                int conflict_budget = 0, bool acyclic_models = true) {
    std::vector<Literal> assumptions;
    assumptions.reserve(locations.size());
    for (const Index v : locations)
      if (const Literal selector = encoding_.selector(v); selector != 0)
        assumptions.push_back(selector);
    for (int cuts = 0;; ++cuts) {
      if (conflict_budget > 0) {
        if (cuts >= 5000) return Verdict::unknown;
        solver_.limit_next_solve(conflict_budget);
      }
      switch (solver_.solve(assumptions)) {
        case SatSolver::Outcome::stopped:
          return stop_.should_stop_now(0) ? Verdict::stopped : Verdict::unknown;
        case SatSolver::Outcome::unsatisfiable:
          if (core) {
            core->clear();
            for (const Index v : locations)
              if (const Literal selector = encoding_.selector(v);
                  selector != 0 && solver_.failed(selector))
                core->push_back(v);
          }
          return Verdict::unsatisfiable;
        case SatSolver::Outcome::satisfiable: {
          if (!acyclic_models) return Verdict::satisfiable;
          // Locations outside the set are free, so a model may have cycles with no directed
          // face (around a free source or sink): cut them until the model is acyclic.
          const Map map = encoding_.decode([&](Literal l) { return solver_.value(l); });
          const auto cycle = find_directed_cycle(structure_, map);
          if (!cycle) return Verdict::satisfiable;
          solver_.add_clause(encoding_.cycle_cut(*cycle));
        }
      }
    }
  }
  std::uint64_t solve_calls() const { return solver_.solve_calls(); }

 private:
  static MapSatEncodingOptions selector_options() {
    MapSatEncodingOptions o;
    o.face_switches = false;  // they rely on every location's conditions
    o.location_selectors = true;
    return o;
  }
  const Structure& structure_;
  StopCondition& stop_;
  MapSatEncoding encoding_;
  SatSolver solver_;
};

std::vector<Index> all_locations(const Structure& s) {
  std::vector<Index> out;
  for (Index v = 0; v < s.cell_count(); ++v)
    if (s.is_location(v)) out.push_back(v);
  return out;
}

}  // namespace

std::optional<ConflictingLocations> find_conflicting_locations(const Structure& structure,
                                                               const CompileOptions& options) {
  StopCondition stop(options);
  SubsetSolver solver(structure, stop);
  std::vector<Index> core;
  if (solver.solve(all_locations(structure), &core) != SubsetSolver::Verdict::unsatisfiable)
    return std::nullopt;
  // Shrinking by deletion, in blocks first (as in QuickXplain, Junker 2004): drop a block of
  // locations; if the rest still conflicts, keep the (possibly much smaller) new core. Blocks
  // halve down to single locations. While blocks are large, a query only asks whether the
  // clauses are satisfiable at all (quick: no cycle cuts), which proves nothing when they are;
  // single locations are asked properly: if the rest is satisfied by an acyclic orientation, the
  // location is necessary, and it stays necessary in every smaller core (a core without it would
  // lie in a satisfiable set). Each query gets a conflict budget, so that one hard query does not
  // use up the time: a location whose query ran out is kept, unproved.
  constexpr int query_budget = 100000;
  std::vector<std::uint8_t> necessary(structure.cell_count(), 0),
      unproved(structure.cell_count(), 0);
  bool stopped = false;
  std::size_t block = std::max<std::size_t>(1, core.size() / 2);
  while (!stopped) {
    bool shrunk = false;
    std::vector<Index> open;
    for (const Index v : core)
      if (!necessary[v] && !unproved[v]) open.push_back(v);
    if (open.empty()) break;
    block = std::min(block, open.size());
    for (std::size_t first = 0; first < open.size() && !shrunk && !stopped; first += block) {
      const std::size_t last = std::min(open.size(), first + block);
      std::vector<std::uint8_t> dropped(structure.cell_count(), 0);
      for (std::size_t k = first; k < last; ++k) dropped[open[k]] = 1;
      std::vector<Index> rest;
      for (const Index v : core)
        if (!dropped[v]) rest.push_back(v);
      std::vector<Index> smaller;
      const SubsetSolver::Verdict verdict = solver.solve(rest, &smaller, query_budget, block == 1);
      if (verdict == SubsetSolver::Verdict::stopped) {
        stopped = true;
      } else if (verdict == SubsetSolver::Verdict::unsatisfiable) {
        core = std::move(smaller);
        shrunk = true;
      } else if (block == 1) {
        (verdict == SubsetSolver::Verdict::satisfiable ? necessary : unproved)[open[first]] = 1;
      }
    }
    if (!shrunk && block > 1) block /= 2;
  }
  ConflictingLocations conflict;
  conflict.locations = core;
  std::sort(conflict.locations.begin(), conflict.locations.end());
  conflict.proved_minimal =
      std::all_of(core.begin(), core.end(), [&](Index v) { return necessary[v] != 0; });
  conflict.solver_calls = solver.solve_calls();
  return conflict;
}

std::optional<bool> local_conditions_satisfiable(const Structure& structure,
                                                 std::span<const Index> locations,
                                                 const CompileOptions& options) {
  StopCondition stop(options);
  SubsetSolver solver(structure, stop);
  switch (solver.solve(locations)) {
    case SubsetSolver::Verdict::satisfiable:
      return true;
    case SubsetSolver::Verdict::unsatisfiable:
      return false;
    case SubsetSolver::Verdict::stopped:
    case SubsetSolver::Verdict::unknown:
      break;
  }
  return std::nullopt;
}

std::string describe(const Structure& structure, const ConflictingLocations& conflict) {
  constexpr std::size_t listed = 40;
  std::string cells;
  for (std::size_t k = 0; k < conflict.locations.size() && k < listed; ++k) {
    if (k) cells += ' ';
    cells += format_cell(structure, conflict.locations[k]);
  }
  if (conflict.locations.size() > listed)
    cells += fmt::format(" and {} more", conflict.locations.size() - listed);
  return fmt::format(
      "these {} locations cannot be ordered together (their Property 2, start and exit roles and "
      "traversable ways in and out admit no acyclic map): {}; {}",
      conflict.locations.size(), cells,
      conflict.proved_minimal ? "proved minimal: without any one of them the others can be "
                                "satisfied"
                              : "not proved minimal (the shrinking ran out of time, or some "
                                "queries out of their budget)");
}

std::unique_ptr<Compiler> make_sat_compiler() { return std::make_unique<SatCompiler>(); }

}  // namespace termes
