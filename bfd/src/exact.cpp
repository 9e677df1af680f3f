// `exact` (docs/compilers.md): cheap certificates, then Alg. 1 as bfd-planar runs it, then the
// full certificates, then a complete search over removal orders.
#include "bfd/exact.hpp"

#include <limits>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>

#include "bfd/disassembly.hpp"
#include "bfd/planar.hpp"
#include "bfd/removal_search.hpp"
#include "termes/certificates.hpp"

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
    return "certificates, then breadth-first disassembly (Sec. 6), then a complete search over "
           "removal orders (Sec. 6.1); complete";
  }
  bool is_complete() const override { return true; }

  CompileResult compile(const Structure& structure, const CompileOptions& options) const override {
    const StopCondition clock(options);
    // 1. A certificate that costs nothing: Property 2 at an exit, neighbouring exits.
    if (const auto certificate = check_exits(structure)) return unbuildable(*certificate, "exits");

    // 2. Alg. 1 exactly as bfd-planar runs it: when it succeeds, exact costs what it costs.
    CompileResult greedy = greedy_disassembly(structure, options, GreedyPolicy::breadth_first);
    if (greedy.status == CompileStatus::map) {
      greedy.statistics.extra.emplace_back("decided_by_bfd_planar", 1);
      return greedy;
    }
    // 2b. A greedy that gets stuck less often (docs/results.md): retried at every neighbour's
    // removal, farthest from the start first. Still linear, still incomplete.
    CompileResult patient = greedy_disassembly(structure, remaining_options(options, clock),
                                               GreedyPolicy::farthest_from_start);
    if (patient.status == CompileStatus::map) {
      patient.statistics.extra.emplace_back("decided_by_greedy", 1);
      return patient;
    }

    // 3. The full certificates (only now: they cost a few linear passes with Boost.Graph).
    for (const auto check : {check_connected, check_biconnected, check_forced_opposing_inputs})
      if (const auto certificate = check(structure)) return unbuildable(*certificate, "certificate");

    // 4. The complete search.
    const CompileOptions rest = remaining_options(options, clock);
    StopCondition stop(rest);
    const RemovalSearchOutcome search = search_removal_order(structure, stop);
    CompileResult result;
    result.statistics.nodes = greedy.statistics.nodes + patient.statistics.nodes + search.nodes;
    result.statistics.failures = search.dead_ends;
    result.statistics.extra = {{"search_nodes", static_cast<double>(search.nodes)},
                               {"search_dead_ends", static_cast<double>(search.dead_ends)},
                               {"search_memo_hits", static_cast<double>(search.memo_hits)},
                               {"search_safe_moves", static_cast<double>(search.safe_moves)},
                               {"search_memo_states", static_cast<double>(search.memo_states)}};
    switch (search.end) {
      case RemovalSearchEnd::found:
        result.status = CompileStatus::map;
        result.map = map_from_removal_order(structure, search.order);
        result.statistics.extra.emplace_back("decided_by_search", 1);
        break;
      case RemovalSearchEnd::exhausted:
        result.status = CompileStatus::unbuildable;
        result.reason = fmt::format(
            "exhaustive search over removal orders (Sec. 6.1): no order from the exits removes "
            "every location ({} removals tried, {} dead ends, {} states recognised as failed)",
            search.nodes, search.dead_ends, search.memo_hits);
        result.statistics.extra.emplace_back("decided_by_search", 1);
        break;
      case RemovalSearchEnd::stopped:
        result.status = CompileStatus::undecided;
        result.reason = fmt::format(
            "{} during the complete search ({} removals tried, at most {} of {} locations "
            "removed); breadth-first disassembly got stuck and no certificate applies",
            stop.reason(), search.nodes, search.deepest, structure.location_count());
        break;
    }
    return result;
  }
};

}  // namespace

CompileResult greedy_disassembly(const Structure& structure, const CompileOptions& options,
                                 GreedyPolicy policy) {
  switch (policy) {
    case GreedyPolicy::breadth_first: return make_planar_bfd_compiler()->compile(structure, options);
    case GreedyPolicy::patient_fifo:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal});
    case GreedyPolicy::farthest_from_start:
      return compile_by_breadth_first_disassembly<PlanarFaceConnectivity>(
          structure, options, {RetryPolicy::on_neighbour_removal},
          FarthestFromStartFrontier(structure));
  }
  throw std::invalid_argument("unknown greedy policy");
}

std::unique_ptr<Compiler> make_exact_compiler() { return std::make_unique<ExactCompiler>(); }

}  // namespace termes::bfd
