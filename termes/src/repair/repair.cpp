#include "termes/repair/repair.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "termes/compilers/exact/map_sat_encoding.hpp"
#include "termes/compilers/exact/sat_compiler.hpp"
#include "termes/compilers/exact/sat_solver.hpp"
#include "termes/model/grid.hpp"
#include "termes/model/validator.hpp"

namespace termes {

const char* to_string(HeightChangeDirection direction) {
  switch (direction) {
    case HeightChangeDirection::raise:
      return "raise";
    case HeightChangeDirection::lower:
      return "lower";
    case HeightChangeDirection::any:
      return "any";
  }
  return "?";
}

const char* to_string(RepairStatus status) {
  switch (status) {
    case RepairStatus::repaired:
      return "repaired";
    case RepairStatus::none_within_limit:
      return "none-within-limit";
    case RepairStatus::undecided:
      return "undecided";
  }
  return "?";
}

std::vector<Height> candidate_heights(const Structure& structure, Index v,
                                      const RepairOptions& options,
                                      const std::vector<std::uint8_t>& keep) {
  const Height target = structure.height(v);
  std::vector<Height> candidates{target};
  if (!structure.is_location(v)) {
    // Adding a location adds bricks: not with "lower only".
    if (!options.allow_add || options.direction == HeightChangeDirection::lower) return candidates;
    // A hole that may become a location: as high as a neighbour's target, or one brick off,
    // so that it can be entered from that neighbour.
    for (const Direction d : all_directions)
      if (const Index u = structure.neighbour(v, d); u != no_index)
        for (std::int64_t delta = -1; delta <= 1; ++delta) {
          const std::int64_t h = static_cast<std::int64_t>(structure.height(u)) + delta;
          if (h >= 1 && h <= static_cast<std::int64_t>(max_height))
            candidates.push_back(static_cast<Height>(h));
        }
    std::sort(candidates.begin() + 1, candidates.end());
    candidates.erase(std::unique(candidates.begin() + 1, candidates.end()), candidates.end());
    return candidates;
  }
  if (structure.is_start(v) || structure.is_exit(v) || (!keep.empty() && keep[v]))
    return candidates;
  std::vector<Height> others;
  const auto consider = [&](std::int64_t h) {
    if (h < 1 || h > static_cast<std::int64_t>(max_height) || h == target) return;
    if (options.direction == HeightChangeDirection::raise && h < target) return;
    if (options.direction == HeightChangeDirection::lower && h > target) return;
    others.push_back(static_cast<Height>(h));
  };
  const auto t = static_cast<std::int64_t>(target);
  for (std::int64_t step = 1; step <= static_cast<std::int64_t>(options.max_step); ++step) {
    consider(t + step);
    consider(t - step);
  }
  for (const Direction d : all_directions)
    if (const Index u = structure.neighbour(v, d); u != no_index)
      for (std::int64_t delta = -1; delta <= 1; ++delta)
        consider(static_cast<std::int64_t>(structure.height(u)) + delta);
  std::sort(others.begin(), others.end());
  others.erase(std::unique(others.begin(), others.end()), others.end());
  candidates.insert(candidates.end(), others.begin(), others.end());
  if (options.allow_remove) candidates.push_back(0);
  return candidates;
}

std::vector<HeightChange> height_changes(const Structure& original, const Structure& changed) {
  if (original.rows() != changed.rows() || original.cols() != changed.cols())
    throw std::invalid_argument(
        fmt::format("the structures have different grids: {} x {} and {} x {}", original.rows(),
                    original.cols(), changed.rows(), changed.cols()));
  std::vector<HeightChange> changes;
  for (Index v = 0; v < original.cell_count(); ++v)
    if (original.height(v) != changed.height(v))
      changes.push_back({v, original.height(v), changed.height(v)});
  return changes;
}

std::string describe(const Structure& structure, const HeightChange& change) {
  return fmt::format("{}: {} -> {}", format_cell(structure, change.location), change.from,
                     change.to);
}

std::string describe_in_words(const Structure& structure, const HeightChange& change) {
  const auto level = [](Height h) {
    return h == 0 ? std::string("a hole") : fmt::format("height {}", h);
  };
  if (change.from != 0 && change.to != 0)
    return fmt::format("{} from height {} to {}", format_cell(structure, change.location),
                       change.from, change.to);
  return fmt::format("{} from {} to {}", format_cell(structure, change.location),
                     level(change.from), level(change.to));
}

std::optional<RepairSuggestion> suggest_repair(const Structure& structure, const Compiler& checker,
                                               double seconds, const std::atomic<bool>* cancel) {
  RepairOptions options;
  options.allow_add = true;
  options.limits.time_limit_seconds = seconds;
  options.limits.cancel = cancel;
  RepairResult repair = repair_structure(structure, options, checker);
  if (repair.status != RepairStatus::repaired || repair.changes.empty()) return std::nullopt;
  const std::size_t k = repair.changes.size();
  constexpr std::size_t listed = 4;
  std::string what;
  for (std::size_t i = 0; i < k && i < listed; ++i)
    what += (i == 0                                        ? ""
             : i + 1 == std::min(k, listed) && k <= listed ? " and "
                                                           : ", ") +
            describe_in_words(structure, repair.changes[i]);
  if (k > listed) what += fmt::format(" and {} more", k - listed);
  const bool adds = std::any_of(repair.changes.begin(), repair.changes.end(),
                                [](const HeightChange& c) { return c.from == 0; });
  std::string text = fmt::format(
      "changing {} makes it buildable ({}): termes repair{}", what,
      repair.proved_fewest
          ? (k == 1 ? "the fewest changes" : fmt::format("the fewest, {}", k))
          : fmt::format("found within {:.3g} s; at least {} needed", seconds, repair.lower_bound),
      adds ? " --allow-add" : "");
  return RepairSuggestion{std::move(repair), std::move(text)};
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The totalizer of Bailleux and Boufkhad ("Efficient CNF encoding of Boolean cardinality
// constraints", CP 2003), cut at `cap` outputs: output j (0-based) is implied by "at least j + 1
// of the inputs are true" (the last output by "at least cap"). Only this direction is written:
// assuming an output false bounds the count from above, which is all the search needs. About
// n log n clauses for a small cap.
class CappedTotalizer {
 public:
  CappedTotalizer(ClauseSink& sink, int& next_variable, std::size_t cap)
      : sink_(sink), next_variable_(next_variable), cap_(cap) {}

  std::vector<Literal> outputs(std::span<const Literal> inputs) {
    if (inputs.size() <= 1) return {inputs.begin(), inputs.end()};
    const std::size_t middle = inputs.size() / 2;
    const std::vector<Literal> left = outputs(inputs.first(middle));
    const std::vector<Literal> right = outputs(inputs.subspan(middle));
    const std::size_t size = std::min(cap_, left.size() + right.size());
    std::vector<Literal> out(size);
    for (Literal& o : out) o = next_variable_++;
    const auto at_least = [&](std::size_t count) { return out[std::min(count, size) - 1]; };
    for (std::size_t i = 0; i < left.size(); ++i) add({-left[i], at_least(i + 1)});
    for (std::size_t j = 0; j < right.size(); ++j) add({-right[j], at_least(j + 1)});
    for (std::size_t i = 0; i < left.size(); ++i)
      for (std::size_t j = 0; j < right.size(); ++j)
        add({-left[i], -right[j], at_least(i + j + 2)});
    return out;
  }

  std::uint64_t clause_count() const { return clause_count_; }

 private:
  void add(std::initializer_list<Literal> clause) {
    ++clause_count_;
    sink_.add_clause(std::span<const Literal>(clause.begin(), clause.size()));
  }
  ClauseSink& sink_;
  int& next_variable_;
  std::size_t cap_;
  std::uint64_t clause_count_ = 0;
};

// The repair formula: the face encoding without its traversable ways, the height choices, the
// traversability of each edge as a function of them, and the ways stated over those. The search
// adds the counters it needs (add_counter) to the same solver.
class RepairFormula {
 public:
  RepairFormula(const Structure& structure, const std::vector<std::vector<Height>>& candidates,
                bool face_switches, StopCondition& clock)
      : structure_(structure),
        candidates_(candidates),
        encoding_(structure, encoding_options(face_switches)),
        solver_(std::make_unique<SatSolver>(&clock, "repair search")) {
    // No bounded variable elimination: the search calls the solver hundreds of times under
    // assumptions that change from call to call, and CaDiCaL eliminated and restored variables
    // at every call. On 300 x 300 terrain the lower bound then reached 4 changes in 60 s, 12
    // without elimination (docs/results.md, "Repair").
    solver_->set_option("elim", 0);
    next_variable_ = encoding_.variable_count() + 1;
    first_height_variable_.assign(structure.cell_count(), 0);
    for (Index v = 0; v < structure.cell_count(); ++v)
      if (candidates_[v].size() > 1) {
        first_height_variable_[v] = next_variable_;
        next_variable_ += static_cast<int>(candidates_[v].size());
        unchanged_.push_back(first_height_variable_[v]);  // the target
      }
    // Cells that may be holes (candidate 0: a removable location, or a hole that may become a
    // location): the encoding's clauses hold only where the locations they concern are there.
    std::vector<Literal> absent(structure.cell_count(), 0);
    bool removable = false;
    for (Index v = 0; v < structure.cell_count(); ++v) {
      if (candidates_[v].size() < 2) continue;
      const auto zero = std::find(candidates_[v].begin(), candidates_[v].end(), Height{0});
      if (zero == candidates_[v].end()) continue;
      absent[v] = height_literal(v, static_cast<std::size_t>(zero - candidates_[v].begin()));
      removable = true;
    }
    if (removable) encoding_.guard_by_presence(std::move(absent), next_variable_);
    written_ = encoding_.write(*solver_, &clock) && write_height_choices(clock) &&
               write_traversable_ways(clock);
    if (!written_) return;
    set_phases();
    written_ = !clock.should_stop_now(0);
  }

  bool written() const { return written_; }
  SatSolver& solver() { return *solver_; }
  const MapSatEncoding& encoding() const { return encoding_; }
  // Per changeable location the literal "it keeps its target height", in location order.
  const std::vector<Literal>& unchanged() const { return unchanged_; }
  // A counter over `inputs` (written now): output j is implied by "at least j + 1 true".
  std::vector<Literal> add_counter(std::span<const Literal> inputs, std::size_t cap) {
    CappedTotalizer counter(*solver_, next_variable_, cap);
    std::vector<Literal> at_least = counter.outputs(inputs);
    extra_clauses_ += counter.clause_count();
    return at_least;
  }
  int variable_count() const { return next_variable_ - 1; }
  std::uint64_t clause_count() const { return encoding_.clause_count() + extra_clauses_; }

  // The chosen height of v in the solver's model.
  Height chosen_height(Index v) const {
    for (std::size_t k = 1; k < candidates_[v].size(); ++k)
      if (solver_->value(height_literal(v, k))) return candidates_[v][k];
    return candidates_[v].front();
  }

 private:
  static MapSatEncodingOptions encoding_options(bool face_switches) {
    MapSatEncodingOptions options;
    options.traversable_ways = false;  // stated below, over the chosen heights
    options.face_switches = face_switches;
    // The same premise as the switch bounds: every location's conditions.
    options.start_rectangles = face_switches;
    return options;
  }
  // The literal "v has its k-th candidate height"; 0 stands for "true" (a fixed location).
  Literal height_literal(Index v, std::size_t k) const {
    return first_height_variable_[v] == 0 ? 0 : first_height_variable_[v] + static_cast<int>(k);
  }
  void add(std::span<const Literal> clause) {
    ++extra_clauses_;
    solver_->add_clause(clause);
  }

  // Every 4096 locations, whether the clock says to stop.
  static bool stop_now(StopCondition& clock, Index v) {
    return (v & 4095u) == 0 && clock.should_stop_now(0);
  }

  bool write_height_choices(StopCondition& clock) {
    std::vector<Literal> clause;
    for (Index v = 0; v < structure_.cell_count(); ++v) {
      if (stop_now(clock, v)) return false;
      const std::size_t n = candidates_[v].size();
      if (n < 2) continue;
      clause.clear();
      for (std::size_t k = 0; k < n; ++k) clause.push_back(height_literal(v, k));
      add(clause);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const std::array<Literal, 2> not_both{-height_literal(v, i), -height_literal(v, j)};
          add(not_both);
        }
    }
    return true;
  }

  // Whether two chosen heights make an edge traversable (0: a removed location, no edge).
  static bool close(Height a, Height b) { return a != 0 && b != 0 && (a > b ? a - b : b - a) <= 1; }

  // The literal "the edge e is traversable and points from `from` to its other end", with the
  // clauses that give it that meaning in one direction (it implies both), or 0 if e is never
  // traversable. Made once per dart.
  Literal traversable_and_points(LocationEdges::Id e, Index from, Index to) {
    const Literal traversable = traversable_literal(e);
    if (traversable == never) return 0;
    const Literal points = encoding_.points(from, to);
    if (traversable == always) return points;
    Literal& both = dart_literal_[2 * e + (from == encoding_.edges().first(e) ? 0 : 1)];
    if (both == 0) {
      both = next_variable_++;
      add(std::array<Literal, 2>{-both, points});
      add(std::array<Literal, 2>{-both, traversable});
    }
    return both;
  }

  static constexpr Literal never = 0;
  static constexpr Literal always = std::numeric_limits<Literal>::max();

  // never, always, or a variable implying that the chosen heights of e's ends differ by <= 1:
  // for every candidate of one end, "traversable and this height" implies one of the other end's
  // candidates within one brick (written from both ends, for propagation).
  Literal traversable_literal(LocationEdges::Id e) {
    Literal& t = edge_literal_[e];
    if (t != unset) return t;
    const Index a = encoding_.edges().first(e), b = encoding_.edges().second(e);
    bool some = false, all = true;
    for (const Height ha : candidates_[a])
      for (const Height hb : candidates_[b])
        if (close(ha, hb))
          some = true;
        else
          all = false;
    if (!some) return t = never;
    if (all) return t = always;
    t = next_variable_++;
    std::vector<Literal> clause;
    for (const auto& [here, there] : {std::pair{a, b}, std::pair{b, a}}) {
      for (std::size_t k = 0; k < candidates_[here].size(); ++k) {
        clause.assign({-t});
        if (const Literal h = height_literal(here, k); h != 0) clause.push_back(-h);
        bool satisfied = false;
        for (std::size_t j = 0; j < candidates_[there].size(); ++j)
          if (close(candidates_[here][k], candidates_[there][j])) {
            const Literal h = height_literal(there, j);
            if (h == 0)
              satisfied = true;
            else
              clause.push_back(h);
          }
        if (!satisfied) add(clause);
      }
    }
    return t;
  }

  // At every location but the start a traversable incoming edge, at every location but an exit
  // a traversable outgoing one (docs/compilers.md, "sat": with the rest of the encoding they give
  // Properties 3 and 4).
  bool write_traversable_ways(StopCondition& clock) {
    edge_literal_.assign(encoding_.edges().count(), unset);
    dart_literal_.assign(2 * encoding_.edges().count(), 0);
    std::vector<Literal> clause;
    for (Index v = 0; v < structure_.cell_count(); ++v) {
      if (stop_now(clock, v)) return false;
      if (!structure_.is_location(v)) continue;
      for (const bool incoming : {true, false}) {
        if (incoming ? structure_.is_start(v) : structure_.is_exit(v)) continue;
        clause.clear();
        for (const Direction d : all_directions) {
          const Index u = structure_.neighbour(v, d);
          if (u == no_index) continue;
          const LocationEdges::Id e = encoding_.edges().toward(v, d);
          const Literal l =
              incoming ? traversable_and_points(e, u, v) : traversable_and_points(e, v, u);
          if (l != 0) clause.push_back(l);
        }
        if (const Literal a = encoding_.absent(v); a != 0) clause.push_back(a);  // unless removed
        add(clause);  // empty: no candidates give v a way in (out), and no repair exists
      }
    }
    return true;
  }

  void set_phases() {
    set_away_from_start_phases(structure_, encoding_, *solver_);
    for (Index v = 0; v < structure_.cell_count(); ++v)
      for (std::size_t k = 0; k < candidates_[v].size() && first_height_variable_[v] != 0; ++k)
        solver_->set_phase(k == 0 ? height_literal(v, k) : -height_literal(v, k));
  }

  static constexpr Literal unset = -1;
  const Structure& structure_;
  const std::vector<std::vector<Height>>& candidates_;
  MapSatEncoding encoding_;
  std::unique_ptr<SatSolver> solver_;
  int next_variable_ = 0;
  std::vector<int> first_height_variable_;  // per cell; 0 for a fixed location
  std::vector<Literal> edge_literal_;       // per edge: never, always, a variable or unset
  std::vector<Literal> dart_literal_;       // per dart: "traversable and points this way", or 0
  std::vector<Literal> unchanged_;
  std::uint64_t extra_clauses_ = 0;
  bool written_ = false;
};

// Whether the location graph (all neighbouring pairs, steep ones too) is connected: the faces
// of the encoding need that, and heights cannot join its components.
bool location_graph_connected(const Structure& structure) {
  return BreadthFirstSearcher(structure.cell_count())
             .search(LocationGraph(structure), structure.start()) == structure.location_count();
}

}  // namespace

RepairResult repair_structure(const Structure& structure, const RepairOptions& options,
                              const Compiler& checker) {
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw std::invalid_argument(problem);
  std::vector<std::uint8_t> keep(structure.cell_count(), 0);
  for (const Index v : options.keep) {
    if (v >= structure.cell_count() || !structure.is_location(v))
      throw std::invalid_argument(fmt::format(
          "kept cell {} is not a location of the structure",
          v < structure.cell_count() ? format_cell(structure, v) : "#" + std::to_string(v)));
    keep[v] = 1;
  }
  RepairResult result;
  std::size_t best_changes = 0;  // of the repair in hand, if any
  bool have_repair = false;
  // The solver's progress reports (its conflicts) name the lower bound reached so far, and the
  // repair in hand.
  CompileOptions limits = options.limits;
  std::string phase;
  if (options.limits.progress)
    limits.progress = [&](const CompileProgress& p) {
      CompileProgress named = p;
      if (p.phase == "repair search") {
        phase = fmt::format("at least {} change{} needed{}; conflicts", result.lower_bound,
                            result.lower_bound == 1 ? "" : "s",
                            have_repair ? fmt::format(", {} found", best_changes) : "");
        named.phase = phase;
      }
      options.limits.progress(named);
    };
  StopCondition clock(limits);
  auto& stats = result.statistics;
  std::vector<std::vector<Height>> candidates(structure.cell_count());
  std::size_t candidate_count = 0;
  // With allow_add the formula is written for the structure with every hole that may become a
  // location made one (at its first candidate height; heights enter only through the choices),
  // and those cells may be absent, as removable locations may.
  Structure encoded = structure;
  for (Index v = 0; v < structure.cell_count(); ++v) {
    candidates[v] = candidate_heights(structure, v, options, keep);
    candidate_count += candidates[v].size() - 1;
    if (!structure.is_location(v) && candidates[v].size() > 1)
      encoded.set_height(v, candidates[v][1]);
  }
  if (!location_graph_connected(encoded)) {
    result.status = RepairStatus::none_within_limit;
    result.reason = fmt::format(
        "the locations fall apart into separate groups with no neighbouring pair between them; "
        "no change of heights joins them{}",
        options.allow_add ? ", nor a location added beside one" : " (--allow-add may join them)");
    return result;
  }

  const auto begin = std::chrono::steady_clock::now();
  std::vector<std::vector<Literal>> cuts;  // cycle cuts
  std::uint64_t solve_calls = 0, counters = 0;
  double encode_seconds = 0;
  std::unique_ptr<RepairFormula> formula;
  const auto record = [&] {
    stats.extra = {{"candidate_heights", static_cast<double>(candidate_count)},
                   {"variables", formula ? formula->variable_count() : 0},
                   {"clauses", formula ? static_cast<double>(formula->clause_count()) : 0},
                   {"conflicts", formula ? static_cast<double>(formula->solver().conflicts()) : 0},
                   {"solve_calls", static_cast<double>(solve_calls)},
                   {"cycle_cuts", static_cast<double>(cuts.size())},
                   {"counters", static_cast<double>(counters)},
                   {"encode_seconds", encode_seconds},
                   {"seconds", seconds_since(begin)}};
    stats.nodes = formula ? formula->solver().conflicts() : 0;
    stats.seconds = seconds_since(begin);
  };
  const std::string candidates_named = fmt::format(
      "each change to a candidate height: within {} of the target or within one of a "
      "neighbour's target{}{}{}",
      options.max_step,
      options.direction == HeightChangeDirection::any
          ? ""
          : fmt::format(", {} only", to_string(options.direction)),
      options.allow_remove ? ", or removed" : "",
      options.allow_add ? ", or a hole beside a location made one"
                        : "; --allow-add also lets a hole become a location");

  clock.report("encoding", 0, 0);
  formula = std::make_unique<RepairFormula>(encoded, candidates, options.face_switches, clock);
  encode_seconds = seconds_since(begin);
  SatSolver& solver = formula->solver();
  std::vector<Literal> changed;
  for (const Literal l : formula->unchanged()) changed.push_back(-l);
  const MapSatEncoding& encoding = formula->encoding();

  // The repair of the solver's model, or nothing if its map has a directed cycle (then cut, for
  // the next call; faces merged around absent cells have no cycle clauses). Throws if the
  // model's map is not valid: the formula would be wrong.
  struct Found {
    Structure structure;
    Map map;
  };
  const auto repair_of_model = [&]() -> std::optional<Found> {
    Structure repaired = structure;
    for (Index v = 0; v < structure.cell_count(); ++v)
      if (candidates[v].size() > 1) repaired.set_height(v, formula->chosen_height(v));
    Map map = encoding.decode(repaired, [&](Literal l) { return solver.value(l); });
    if (encoding.guarded() || !encoding.roles_on_outer_face())
      if (const auto cycle = find_directed_cycle(repaired, map)) {
        cuts.push_back(encoding.cycle_cut(*cycle));
        solver.add_clause(cuts.back());
        return std::nullopt;
      }
    const ValidationReport report = validate_map(repaired, map);
    if (!report.valid())
      throw std::logic_error(
          "repair: the formula's model is not a valid map of the repaired structure: " +
          report.lines(1).front());
    return Found{std::move(repaired), std::move(map)};
  };
  // Solves under `assumptions` until a model without a cycle, within `conflicts` per call (0:
  // none) and the clock. Nothing if unsatisfiable or stopped (`outcome` says which).
  const auto solve_for_repair = [&](const std::vector<Literal>& assumptions, int conflicts,
                                    SatSolver::Outcome& outcome) -> std::optional<Found> {
    for (;;) {
      if (conflicts > 0) solver.limit_next_solve(conflicts);
      ++solve_calls;
      outcome = solver.solve(assumptions);
      if (outcome != SatSolver::Outcome::satisfiable) return std::nullopt;
      if (auto found = repair_of_model()) return found;
    }
  };
  std::optional<Found> best;  // the repair in hand (not proved fewest)
  const auto keep_if_better = [&](std::optional<Found> found) {
    if (!found) return;
    const std::size_t count = height_changes(structure, found->structure).size();
    if (best && count >= best_changes) return;
    best = std::move(found);
    best_changes = count;
    have_repair = true;
  };

  // The repair at the end: the independent check by the registry's exact compiler (within what
  // is left of the time limit) and the result.
  const auto finish = [&](Found found, bool proved) {
    result.changes = height_changes(structure, found.structure);
    result.proved_fewest = proved;
    if (proved && result.changes.size() != result.lower_bound)
      throw std::logic_error(fmt::format(
          "repair: {} changes found where fewer than {} were proved impossible and at most {} "
          "allowed",
          result.changes.size(), result.lower_bound, result.lower_bound));
    record();
    formula.reset();                        // its memory, before exact runs
    CompileOptions check = options.limits;  // without the progress display
    // The checker's defaults, except that a verdict needs no explanation.
    check.parameters.clear();
    if (find_option(checker, "explain-seconds")) check.parameters.emplace("explain-seconds", "0");
    check.progress = nullptr;
    if (options.limits.time_limit_seconds > 0)
      check.time_limit_seconds =
          std::max(1e-3, options.limits.time_limit_seconds - clock.elapsed_seconds());
    const auto check_begin = std::chrono::steady_clock::now();
    Map map = std::move(found.map);
    CompileResult checked = run_compiler(checker, found.structure, check);
    if (checked.status == CompileStatus::unbuildable)
      throw std::logic_error(fmt::format(
          "repair: {} proved the repaired structure unbuildable, yet the validator accepted "
          "the repair's map: {}",
          checker.name(), checked.reason));
    if (checked.status == CompileStatus::map) {
      map = std::move(*checked.map);
      result.reason = fmt::format(
          "checked: {} found a map of the repaired structure, and the validator accepted it",
          checker.name());
    } else {
      result.reason = fmt::format(
          "the validator accepted the repair's map; {} did not finish its own check ({})",
          checker.name(), checked.reason);
    }
    if (!proved)
      result.reason = fmt::format(
                          "{} while looking for fewer changes: not proved the fewest (no repair "
                          "with fewer than {} changes exists; this one has {})\n",
                          clock.reason(), result.lower_bound, result.changes.size()) +
                      result.reason;
    result.status = RepairStatus::repaired;
    result.structure = std::move(found.structure);
    result.map = std::move(map);
    stats.extra.emplace_back("check_seconds", seconds_since(check_begin));
    stats.seconds = seconds_since(begin);
    return result;
  };
  // A repair in hand: any model under `kept` (nothing, or the locations of no core so far kept
  // unchanged) is a repair; then smaller ones, by asking blocks of its changed locations back
  // to their targets (halving the blocks, as in QuickXplain, Junker 2004), each call on the
  // same small budget, and in all at most a quarter of the time limit.
  const double repair_in_hand_until =
      options.limits.time_limit_seconds > 0 ? options.limits.time_limit_seconds / 4 : 0;
  const auto seek_repair_in_hand = [&](const std::vector<Literal>& kept) {
    if (options.repair_in_hand_conflicts == 0) return;
    const auto out_of_share = [&] {
      return clock.should_stop_now(0) ||
             (repair_in_hand_until > 0 && clock.elapsed_seconds() > repair_in_hand_until);
    };
    if (best && out_of_share()) return;
    const int budget =
        static_cast<int>(std::min<std::uint64_t>(options.repair_in_hand_conflicts, 1u << 30));
    SatSolver::Outcome outcome;
    // The first repair in hand may take longer than one budget: further budgets (the solver
    // keeps what it learned) while the share of the time lasts, or, without a time limit, a
    // few.
    for (int round = 0; !best; ++round) {
      keep_if_better(solve_for_repair(kept, budget, outcome));
      if (best || outcome != SatSolver::Outcome::stopped || out_of_share()) break;
      if (repair_in_hand_until == 0 && round >= 4) break;
    }
    if (!best) return;
    const std::vector<Literal>& unchanged = formula->unchanged();
    std::vector<std::size_t> changed_now;  // positions in `unchanged` changed in `best`
    const auto gather = [&] {
      changed_now.clear();
      std::size_t j = 0;
      for (Index v = 0; v < structure.cell_count(); ++v) {
        if (candidates[v].size() < 2) continue;
        if (best->structure.height(v) != structure.height(v)) changed_now.push_back(j);
        ++j;
      }
    };
    gather();
    std::size_t block = std::max<std::size_t>(1, changed_now.size() / 2);
    for (int calls = 0; calls < 256 && !changed_now.empty() && !out_of_share();) {
      bool smaller = false;
      for (std::size_t first = 0; first < changed_now.size() && calls < 256 && !out_of_share();
           first += block) {
        std::vector<std::uint8_t> back(unchanged.size(), 0);
        for (std::size_t k = first; k < std::min(changed_now.size(), first + block); ++k)
          back[changed_now[k]] = 1;
        std::vector<Literal> assumptions;
        std::size_t j = 0;
        for (Index v = 0; v < structure.cell_count(); ++v) {
          if (candidates[v].size() < 2) continue;
          if (back[j] || best->structure.height(v) == structure.height(v))
            assumptions.push_back(unchanged[j]);
          ++j;
        }
        ++calls;
        const std::size_t before = best_changes;
        keep_if_better(solve_for_repair(assumptions, budget, outcome));
        if (best_changes < before) {
          smaller = true;
          break;
        }
      }
      if (smaller) {
        gather();
        block = std::min(block, std::max<std::size_t>(1, changed_now.size() / 2));
      } else if (block > 1) {
        block /= 2;
      } else {
        break;
      }
    }
  };

  // At a limit: the repair in hand if there is one, else undecided.
  const auto stopped = [&](const std::string& where) {
    if (best) return finish(std::move(*best), false);
    result.status = RepairStatus::undecided;
    result.reason = fmt::format("{} {}; no repair with fewer than {} changes exists",
                                clock.reason(), where, result.lower_bound);
    record();
    return result;
  };
  if (!formula->written()) return stopped("while writing the repair formula");

  // Linear search: one counter over every changed literal, bounded by "not more than K".
  std::size_t cap = options.max_changes ? *options.max_changes + 1 : 4;
  std::vector<Literal> more_than;  // more_than[k]: more than k locations changed
  // Core-guided search (OLL: Andres, Kaufmann, Matheis and Schaub, ICLP 2012; Morgado, Dodaro
  // and Marques-Silva, CP 2014): every location starts assumed unchanged; each unsatisfiable
  // core of those assumptions proves one more change necessary and is relaxed by a counter over
  // its literals that allows one of them, and one more each time that counter's bound is itself
  // in a core.
  struct Relaxation {
    std::vector<Literal> inputs;    // literals "violated": a location changed, a bound exceeded
    std::vector<Literal> at_least;  // the counter's outputs (cut at a cap)
    std::size_t allowed = 1;        // assumed: not more than this many inputs true
  };
  std::vector<Relaxation> relaxations;
  std::vector<Literal> kept_unchanged;  // the locations still assumed unchanged
  const bool core_guided = options.search == RepairSearch::core_guided;
  if (core_guided) kept_unchanged = formula->unchanged();

  // Some repair first, however many changes it makes, so that one can be written if the limit
  // stops the search; made smaller, and replaced by better ones found between the cores.
  if (core_guided) seek_repair_in_hand({});
  std::vector<Literal> assumptions;
  for (;;) {
    if (options.max_changes && result.lower_bound > *options.max_changes) {
      result.status = RepairStatus::none_within_limit;
      result.reason =
          fmt::format("no repair with at most {} change{} exists ({})", *options.max_changes,
                      *options.max_changes == 1 ? "" : "s", candidates_named);
      record();
      return result;
    }
    // The repair in hand is the fewest once the lower bound reaches it.
    if (best && result.lower_bound == best_changes) return finish(std::move(*best), true);
    assumptions.clear();
    if (core_guided) {
      assumptions = kept_unchanged;
      for (const Relaxation& r : relaxations)
        if (r.allowed < r.at_least.size()) assumptions.push_back(-r.at_least[r.allowed]);
    } else {
      if (result.lower_bound >= more_than.size() && result.lower_bound < changed.size()) {
        // A counter reaching past the bound (the old one stays, true and unused).
        cap = std::max(2 * cap, result.lower_bound + 1);
        more_than = formula->add_counter(changed, cap);
        ++counters;
      }
      if (result.lower_bound < more_than.size())
        assumptions.push_back(-more_than[result.lower_bound]);
    }
    ++solve_calls;
    const SatSolver::Outcome outcome = solver.solve(assumptions);
    if (outcome == SatSolver::Outcome::stopped)
      return stopped(fmt::format("while looking for a repair with {} changes", result.lower_bound));
    if (outcome == SatSolver::Outcome::unsatisfiable) {
      std::vector<Literal> core;
      for (const Literal a : assumptions)
        if (solver.failed(a)) core.push_back(a);
      if (core.empty()) {
        // Unsatisfiable without any assumption: no choice among the candidates repairs it.
        result.status = RepairStatus::none_within_limit;
        result.reason = fmt::format(
            "no choice of candidate heights makes the structure buildable ({})", candidates_named);
        record();
        return result;
      }
      ++result.lower_bound;
      if (!core_guided) continue;
      const bool first_core_of_these = !best;
      std::vector<Literal> violated;
      for (const Literal a : core) {
        if (const auto it = std::find(kept_unchanged.begin(), kept_unchanged.end(), a);
            it != kept_unchanged.end()) {
          kept_unchanged.erase(it);
          violated.push_back(-a);
          continue;
        }
        for (Relaxation& r : relaxations)
          if (r.allowed < r.at_least.size() && -r.at_least[r.allowed] == a) {
            violated.push_back(r.at_least[r.allowed]);
            ++r.allowed;
            if (r.allowed == r.at_least.size() && r.at_least.size() < r.inputs.size()) {
              r.at_least = formula->add_counter(r.inputs, 2 * r.at_least.size());
              ++counters;
            }
            break;
          }
      }
      if (violated.size() > 1) {
        Relaxation r;
        r.inputs = std::move(violated);
        r.at_least = formula->add_counter(r.inputs, std::min<std::size_t>(r.inputs.size(), 8));
        ++counters;
        relaxations.push_back(std::move(r));
      }
      // Until a repair is in hand, after every core; then now and then (its budget is small
      // next to the search's).
      if (first_core_of_these || result.lower_bound % 4 == 0) seek_repair_in_hand(kept_unchanged);
      continue;
    }
    if (auto found = repair_of_model()) return finish(std::move(*found), true);
  }
}

}  // namespace termes
