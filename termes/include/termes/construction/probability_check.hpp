// Whether a map's transition probabilities (Sec. 8) are ones robots can follow: every location
// with traversable outgoing map edges gives each of them a probability in (0, 1], and they sum to
// 1; steep edges, which robots cannot walk, get none (or 0). Used by `termes validate` and
// `termes simulate` (docs/formats.md, "Maps"). Linear time; no Eigen, no optimisation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"

namespace termes {

enum class ProbabilityProblemKind : std::uint8_t {
  missing,        // a traversable outgoing edge without a probability
  not_a_number,   // NaN, negative or above 1 (only a map built in code; the reader refuses them)
  zero,           // 0 on a traversable edge: robots never take it
  wrong_sum,      // the outgoing probabilities of a location do not sum to 1
  on_steep_edge,  // a probability above 0 on an edge robots cannot walk
};
inline constexpr std::size_t probability_problem_kind_count = 5;
const char* describe(ProbabilityProblemKind kind);

struct ProbabilityProblem {
  ProbabilityProblemKind kind;
  Cell location;        // the tail of the edge, or the location whose probabilities are summed
  std::string message;  // readable; further cells as (r,c)
};

struct ProbabilityCheckOptions {
  double sum_tolerance = 1e-6;   // |sum - 1| allowed per location
  std::size_t max_listed = 100;  // problems listed; all are counted
};

struct ProbabilityReport {
  bool has_probabilities = false;            // false: the map has none, nothing was checked
  std::vector<ProbabilityProblem> problems;  // the listed ones
  std::array<std::uint64_t, probability_problem_kind_count> counts{};  // all, per kind
  std::uint64_t total() const;
  bool ok() const { return total() == 0; }
  // "probabilities at (r,c): message" for the first `limit` listed problems.
  std::vector<std::string> lines(std::size_t limit = ~std::size_t{0}) const;
  // One line: "probabilities: K problems (2 missing, 1 wrong sum)" or "probabilities: fine".
  std::string summary() const;
};

// Checks the probabilities of `map` (which has the structure's grid size). Only edges the map
// directs are looked at; a map without probabilities gives an empty report.
ProbabilityReport check_probabilities(const Structure& structure, const Map& map,
                                      const ProbabilityCheckOptions& options = {});

}  // namespace termes
