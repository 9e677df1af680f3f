// `exact` (docs/compilers.md): cheap certificates, then Alg. 1 as bfd-planar runs it, then a
// patient greedy disassembly, then the full certificates, then the face encoding on a SAT solver.
#include "termes/compilers/exact/exact.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "termes/compilers/csp_models/edge_csp.hpp"
#include "termes/compilers/csp_models/location_csp.hpp"
#include "termes/compilers/exact/certificates.hpp"
#include "termes/compilers/exact/sat_compiler.hpp"
#include "termes/construction/construction_quality.hpp"

namespace termes {

namespace {

CompileResult unbuildable(const UnbuildabilityCertificate& certificate, const char* phase) {
  CompileResult result;
  result.status = CompileStatus::unbuildable;
  result.reason = certificate.reason;
  result.highlighted = certificate.locations;
  result.statistics.extra.emplace_back(fmt::format("decided_by_{}", phase), 1);
  return result;
}

// Up to this many locations, exact's default objective compares the maps of its two greedy
// phases (assessing one with uniform probabilities costs about 10 ms at 10^5 locations):
// beyond, it returns the first as `any` does, so that compile time at 10^6 locations stays
// what it was.
constexpr std::size_t construction_choice_limit = 100'000;

// A map found by one of exact's phases or candidates, named for the statistics ("chosen_NAME",
// "estimated_steps_NAME").
struct Candidate {
  const char* name;
  CompileResult result;
};

// Up to this many locations the default objective also asks the two CSP compilers and the SAT
// solver for a map, each for at most csp_candidate_seconds: on small structures their maps,
// whose value orders and phases point edges away from the start, often build fastest.
constexpr std::size_t csp_candidate_limit = 2'500;
constexpr double csp_candidate_seconds = 0.1;

const CompilerOption& objective_option() {
  static const CompilerOption option{
      "objective",
      fmt::format("with construction, up to {} locations, the map robots are estimated to build "
                  "fastest among those of the two greedy phases (and, up to {} locations, of "
                  "location-csp, edge-csp and sat); any: the first map found",
                  construction_choice_limit, csp_candidate_limit),
      {"construction", "any"},
      "construction",
      {},
      {}};
  return option;
}

bool construction_objective(const CompileOptions& options) {
  return option_value(options, objective_option()) == "construction";
}

// The estimates use optimised probabilities up to csp_candidate_limit locations (100
// projected-gradient steps: about 25 ms at 2,500 locations), uniform ones above.
AssessmentOptions chooser_assessment() {
  AssessmentOptions o;
  o.optimise_up_to_locations = csp_candidate_limit;
  o.optimisation_iterations = 100;
  return o;
}
using MakeCompiler = std::unique_ptr<Compiler> (*)();
constexpr std::pair<const char*, MakeCompiler> csp_candidates[] = {
    {"location_csp", make_location_csp_compiler},
    {"edge_csp", make_edge_csp_compiler},
    // The face encoding with its default phases (edges away from the start): on the Samurai
    // structure of the Napp group's simulator its map builds 6.9 times faster than the greedy
    // phases' (docs/results.md).
    {"sat", make_sat_compiler}};

CompileOptions csp_candidate_options(const CompileOptions& options, StopCondition& clock) {
  CompileOptions o;
  o.cancel = options.cancel;
  o.memory_limit_kb = options.memory_limit_kb;
  o.time_limit_seconds = csp_candidate_seconds;
  // No explain-seconds: the sat candidate runs only where a greedy phase found a map, so it
  // never proves "unbuildable" and never explains.
  if (options.time_limit_seconds > 0)
    o.time_limit_seconds =
        std::max(1e-3, std::min(o.time_limit_seconds, clock.remaining_seconds() / 4));
  return o;
}

// Of valid maps, the one robots are estimated to build fastest (construction_quality.hpp:
// with optimised probabilities where the structure is small enough, else uniform ones). Alg. 1
// removes breadth-first from the exits, so its maps follow the way to the exits and often
// snake; the farthest-first order and the CSP value orders point edges away from the start.
CompileResult faster_to_build(const Structure& structure, std::vector<Candidate> candidates) {
  std::size_t best = 0;
  std::vector<double> estimates;
  std::uint64_t nodes = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    nodes += candidates[k].result.statistics.nodes;
    // Phases often find the same map (on small structures nearly always): assess it once.
    std::size_t same = 0;
    while (same < k && !(*candidates[same].result.map == *candidates[k].result.map)) ++same;
    if (same < k) {
      estimates.push_back(estimates[same]);
      continue;
    }
    const ConstructionAssessment a =
        assess_construction(structure, *candidates[k].result.map, chooser_assessment());
    estimates.push_back(a.optimised ? a.optimised->estimated_steps : a.uniform.estimated_steps);
    if (estimates[k] < estimates[best]) best = k;
  }
  CompileResult chosen = std::move(candidates[best].result);
  chosen.statistics.nodes = nodes;
  chosen.statistics.extra.emplace_back(fmt::format("chosen_{}", candidates[best].name), 1);
  for (std::size_t k = 0; k < candidates.size(); ++k)
    chosen.statistics.extra.emplace_back(fmt::format("estimated_steps_{}", candidates[k].name),
                                         estimates[k]);
  return chosen;
}

// The options for a later phase: what is left of the time limit.
CompileOptions remaining_options(const CompileOptions& options, const StopCondition& clock) {
  CompileOptions rest = options;
  if (options.time_limit_seconds > 0)
    rest.time_limit_seconds = std::max(1e-6, options.time_limit_seconds - clock.elapsed_seconds());
  return rest;
}

class ExactCompiler final : public Compiler {
 public:
  explicit ExactCompiler(ExactPhases phases) : phases_(std::move(phases)) {}
  std::string name() const override { return "exact"; }
  std::string description() const override {
    return "certificates, then breadth-first disassembly (Sec. 6), then the face encoding on the "
           "SAT solver CaDiCaL (as sat); complete";
  }
  bool is_complete() const override { return true; }
  const std::vector<CompilerOption>& declared_options() const override {
    static const std::vector<CompilerOption> options = [] {
      std::vector<CompilerOption> all = sat_options();
      all.push_back(objective_option());
      return all;
    }();
    return options;
  }

  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    StopCondition clock(options);
    bool skipped_certificates = false;
    // 1. A certificate that costs nothing: Property 2 at an exit, neighbouring exits.
    if (const auto certificate = check_exits(structure)) return unbuildable(*certificate, "exits");

    const bool for_construction =
        construction_objective(options) && structure.location_count() <= construction_choice_limit;
    // 2. Alg. 1 exactly as bfd-planar runs it: when it succeeds, exact costs what it costs.
    CompileResult greedy = phases_.breadth_first(structure, options, nullptr);
    if (greedy.status == CompileStatus::map && !for_construction) {
      greedy.statistics.extra.emplace_back("decided_by_bfd_planar", 1);
      return greedy;
    }
    // 2b. A greedy that gets stuck less often (docs/results.md): retried at every neighbour's
    // removal, farthest from the start first. Still linear, and where it succeeds much faster
    // than the solver (2 ms against 60-140 ms on buildable 100 x 100 terrain).
    std::vector<Index> removed;
    CompileResult patient =
        phases_.farthest_from_start(structure, remaining_options(options, clock), &removed);
    const bool greedy_found =
        greedy.status == CompileStatus::map || patient.status == CompileStatus::map;
    if (!for_construction && patient.status == CompileStatus::map) {
      patient.statistics.extra.emplace_back("decided_by_greedy", 1);
      return patient;
    }

    // 3. Where neither greedy found a map: the full certificates (only now: they cost a few
    // linear passes with Boost.Graph). Boost.Graph cannot be interrupted, and the passes take
    // about 1.8 s at 10^6 locations (articulation points 0.65 s, two dominator trees 1.15 s;
    // docs/results.md): under a time limit they run only if twice that is left. Otherwise the
    // solver, which watches the clock, decides alone; the certificates only explain sooner
    // what it proves too.
    if (!greedy_found) {
      const double certificate_seconds = 1.8e-6 * static_cast<double>(structure.location_count());
      if (options.time_limit_seconds <= 0 || clock.remaining_seconds() > 2 * certificate_seconds) {
        for (const auto check : {check_connected, check_biconnected, check_sinkless_rings,
                                 check_forced_opposing_inputs})
          if (const auto certificate = check(structure))
            return unbuildable(*certificate, "certificate");
      } else {
        skipped_certificates = true;
      }
    }

    // The default objective: the maps of the greedy phases and, on small structures, of the
    // CSP compilers and the solver, compared by their estimated construction time. Where no
    // greedy map exists, the solver's map comes from phase 4, which solves that same instance
    // (with the same phases) without the candidates' short limit: it is not solved twice.
    const bool ask_csp_candidates =
        for_construction && structure.location_count() <= csp_candidate_limit;
    std::vector<Candidate> candidates;
    // The CSP compilers' maps (sat's too where a greedy map exists: otherwise the solver's map
    // is phase 4's).
    const auto add_csp_candidates = [&] {
      for (const auto& [name, make] : csp_candidates) {
        if (!greedy_found && std::string_view(name) == "sat") continue;
        CompileResult found = make()->compile(structure, csp_candidate_options(options, clock));
        if (found.status == CompileStatus::map) candidates.push_back({name, std::move(found)});
      }
    };
    if (for_construction && greedy_found) {
      if (greedy.status == CompileStatus::map)
        candidates.push_back({"bfd_planar", std::move(greedy)});
      if (patient.status == CompileStatus::map)
        candidates.push_back({"greedy", std::move(patient)});
      if (ask_csp_candidates) add_csp_candidates();
      return faster_to_build(structure, std::move(candidates));
    }

    // 4. The face encoding on CaDiCaL decides the rest, within the limits.
    // What the greedy removed steers the solver's first guesses with phases=hints.
    CompileResult result = compile_with_face_encoding(structure, options, clock, {removed});
    result.statistics.nodes += greedy.statistics.nodes + patient.statistics.nodes;
    if (skipped_certificates)
      result.statistics.extra.emplace_back("certificates_skipped_for_time", 1);
    // Only a map is compared with the CSP compilers' maps, asked for after the solver: an
    // unbuildable structure costs no candidate.
    if (result.status != CompileStatus::map || !ask_csp_candidates) return result;
    candidates.push_back({"sat", std::move(result)});
    add_csp_candidates();
    return faster_to_build(structure, std::move(candidates));
  }

 private:
  ExactPhases phases_;
};

}  // namespace

std::unique_ptr<Compiler> make_exact_compiler(ExactPhases phases) {
  return std::make_unique<ExactCompiler>(std::move(phases));
}

}  // namespace termes
