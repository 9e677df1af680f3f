// `exact` (docs/compilers.md): cheap certificates, then Alg. 1 as bfd-planar runs it, then a
// patient greedy disassembly, then the full certificates, then the face encoding on a SAT solver.
#include "bfd/exact.hpp"

#include <limits>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>

#include "bfd/disassembly.hpp"
#include "bfd/planar.hpp"
#include "bfd/removal_search.hpp"  // distances_from_start
#include "termes/certificates.hpp"
#include "termes/sat_compiler.hpp"

namespace termes::bfd {

const char* to_string(GreedyPolicy policy) {
  switch (policy) {
    case GreedyPolicy::breadth_first: return "breadth-first (Alg. 1)";
    case GreedyPolicy::patient_fifo: return "patient FIFO";
    case GreedyPolicy::farthest_from_start: return "farthest from the start first";
  }
  return "?";
}

namespace {

// Candidates farthest from the start first (breadth-first distance along traversable steps),
// first come first served among equals. Removing the far side first keeps the unremoved part
// compact around the start, which is what must stay connected. The exits come before
// everything: an exit must be removed before each of its neighbours, and moving the exits to
// the front of a valid order keeps it valid (docs/compilers.md, "Exits first"); an exit near
// the start that waited its turn by distance would block its neighbours and, with several
// exits, made this policy fail on 42% of the buildable 5 x 5 structures of the study.
class FarthestFromStartFrontier {
 public:
  explicit FarthestFromStartFrontier(const Structure& s) : distance_(distances_from_start(s)) {
    for (const Index e : s.exits()) distance_[e] = std::numeric_limits<std::uint32_t>::max();
  }
  void push(Index v) { heap_.push({distance_[v], -static_cast<std::int64_t>(pushed_++), v}); }
  Index pop() {
    const Index v = heap_.top().location;
    heap_.pop();
    return v;
  }
  bool empty() const { return heap_.empty(); }

 private:
  struct Entry {
    std::uint32_t distance;
    std::int64_t order;  // negated push count: earlier pushes first among equal distances
    Index location;
    bool operator<(const Entry& other) const {
      return distance != other.distance ? distance < other.distance : order < other.order;
    }
  };
  std::vector<std::uint32_t> distance_;
  std::priority_queue<Entry> heap_;
  std::uint64_t pushed_ = 0;
};

CompileResult unbuildable(const UnbuildabilityCertificate& certificate, const char* phase) {
  CompileResult result;
  result.status = CompileStatus::unbuildable;
  result.reason = certificate.reason;
  result.highlighted = certificate.locations;
  result.statistics.extra.emplace_back(fmt::format("decided_by_{}", phase), 1);
  return result;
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
  std::string name() const override { return "exact"; }
  std::string description() const override {
    return "certificates, then breadth-first disassembly (Sec. 6), then the face encoding on the "
           "SAT solver CaDiCaL (as sat); complete";
  }
  bool is_complete() const override { return true; }
  std::vector<std::pair<std::string, std::string>> parameters() const override {
    return sat_parameters();
  }

  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    StopCondition clock(options);
    bool skipped_certificates = false;
    // 1. A certificate that costs nothing: Property 2 at an exit, neighbouring exits.
    if (const auto certificate = check_exits(structure)) return unbuildable(*certificate, "exits");

    // 2. Alg. 1 exactly as bfd-planar runs it: when it succeeds, exact costs what it costs.
    CompileResult greedy = greedy_disassembly(structure, options, GreedyPolicy::breadth_first);
    if (greedy.status == CompileStatus::map) {
      greedy.statistics.extra.emplace_back("decided_by_bfd_planar", 1);
      return greedy;
    }
    // 2b. A greedy that gets stuck less often (docs/results.md): retried at every neighbour's
    // removal, farthest from the start first. Still linear, and where it succeeds much faster
    // than the solver (2 ms against 60-140 ms on buildable 100 x 100 terrain).
    std::vector<Index> removed;
    CompileResult patient = greedy_disassembly(structure, remaining_options(options, clock),
                                               GreedyPolicy::farthest_from_start, &removed);
    if (patient.status == CompileStatus::map) {
      patient.statistics.extra.emplace_back("decided_by_greedy", 1);
      return patient;
    }

    // 3. The full certificates (only now: they cost a few linear passes with Boost.Graph).
    // Boost.Graph cannot be interrupted, and the passes take about 1.8 s at 10^6 locations
    // (articulation points 0.65 s, two dominator trees 1.15 s; docs/results.md): under a time
    // limit they run only if twice that is left. Otherwise the solver, which watches the
    // clock, decides alone; the certificates only explain sooner what it proves too.
    const double certificate_seconds = 1.8e-6 * static_cast<double>(structure.location_count());
    if (options.time_limit_seconds <= 0 || clock.remaining_seconds() > 2 * certificate_seconds) {
      for (const auto check : {check_connected, check_biconnected, check_forced_opposing_inputs})
        if (const auto certificate = check(structure))
          return unbuildable(*certificate, "certificate");
    } else {
      skipped_certificates = true;
    }

    // 4. The face encoding on CaDiCaL decides the rest, within the limits.
    // What the greedy removed steers the solver's first guesses with phases=hints.
    CompileResult result = compile_with_face_encoding(structure, options, clock, {removed});
    result.statistics.nodes += greedy.statistics.nodes + patient.statistics.nodes;
    if (skipped_certificates)
      result.statistics.extra.emplace_back("certificates_skipped_for_time", 1);
    return result;
  }
};

}  // namespace

CompileResult greedy_disassembly(const Structure& structure, const CompileOptions& options,
                                 GreedyPolicy policy, std::vector<Index>* removal_order) {
  switch (policy) {
    case GreedyPolicy::breadth_first:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {}, FifoFrontier{}, removal_order);
    case GreedyPolicy::patient_fifo:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal}, FifoFrontier{}, removal_order);
    case GreedyPolicy::farthest_from_start:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal},
          FarthestFromStartFrontier(structure), removal_order);
  }
  throw std::invalid_argument("unknown greedy policy");
}

std::unique_ptr<Compiler> make_exact_compiler() { return std::make_unique<ExactCompiler>(); }

}  // namespace termes::bfd
