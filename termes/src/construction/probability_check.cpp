#include "termes/construction/probability_check.hpp"

#include <cmath>

#include <fmt/format.h>

namespace termes {

const char* describe(ProbabilityProblemKind kind) {
  switch (kind) {
    case ProbabilityProblemKind::missing:
      return "missing";
    case ProbabilityProblemKind::not_a_number:
      return "not a probability";
    case ProbabilityProblemKind::zero:
      return "zero";
    case ProbabilityProblemKind::wrong_sum:
      return "wrong sum";
    case ProbabilityProblemKind::on_steep_edge:
      return "on a steep edge";
  }
  return "?";
}

std::uint64_t ProbabilityReport::total() const {
  std::uint64_t t = 0;
  for (const auto c : counts) t += c;
  return t;
}

std::vector<std::string> ProbabilityReport::lines(std::size_t limit) const {
  std::vector<std::string> out;
  for (const ProbabilityProblem& p : problems) {
    if (out.size() >= limit) break;
    out.push_back(fmt::format("probabilities at {}: {}", format_cell(p.location), p.message));
  }
  return out;
}

std::string ProbabilityReport::summary() const {
  if (!has_probabilities) return "probabilities: none given";
  if (ok()) return "probabilities: every location's sum to 1";
  std::string parts;
  for (std::size_t k = 0; k < probability_problem_kind_count; ++k) {
    if (counts[k] == 0) continue;
    if (!parts.empty()) parts += ", ";
    parts += fmt::format("{} {}", counts[k], describe(static_cast<ProbabilityProblemKind>(k)));
  }
  return fmt::format("probabilities: {} problem{} ({})", total(), total() == 1 ? "" : "s", parts);
}

ProbabilityReport check_probabilities(const Structure& structure, const Map& map,
                                      const ProbabilityCheckOptions& options) {
  ProbabilityReport report;
  report.has_probabilities = map.has_probabilities();
  if (!report.has_probabilities) return report;
  const auto add = [&](ProbabilityProblemKind kind, Index location, auto&& message) {
    ++report.counts[static_cast<std::size_t>(kind)];
    if (report.problems.size() < options.max_listed)
      report.problems.push_back({kind, structure.cell(location), message()});
  };
  for (Index i = 0; i < structure.cell_count(); ++i) {
    if (!structure.is_location(i)) continue;
    double sum = 0;
    bool walkable_child = false, complete = true;
    for (const Direction d : all_directions) {
      const Index n = structure.neighbour(i, d);
      if (n == no_index || !map.points(i, n)) continue;
      const bool given = map.has_probability(i, n);
      const double p = map.probability(i, n);
      if (!structure.traversable(i, n)) {
        // 0 on a steep edge says what is true (robots never take it); more does not.
        if (given && p != 0)
          add(ProbabilityProblemKind::on_steep_edge, i, [&] {
            return fmt::format("{} to {}, an edge robots cannot walk (heights {} and {})", p,
                               format_cell(structure, n), structure.height(i), structure.height(n));
          });
        continue;
      }
      walkable_child = true;
      if (!given) {
        complete = false;
        add(ProbabilityProblemKind::missing, i, [&] {
          return fmt::format("no probability for the edge to {}", format_cell(structure, n));
        });
      } else if (!(p >= 0 && p <= 1)) {
        complete = false;
        add(ProbabilityProblemKind::not_a_number, i, [&] {
          return fmt::format("{} for the edge to {} is not a probability", p,
                             format_cell(structure, n));
        });
      } else {
        sum += p;
        if (p == 0)
          add(ProbabilityProblemKind::zero, i, [&] {
            return fmt::format("0 for the edge to {}: robots never take it",
                               format_cell(structure, n));
          });
      }
    }
    // A location with missing or broken values is reported for those, not for its sum as well.
    if (walkable_child && complete && std::abs(sum - 1.0) > options.sum_tolerance)
      add(ProbabilityProblemKind::wrong_sum, i,
          [&] { return fmt::format("the outgoing probabilities sum to {:.6g}, not 1", sum); });
  }
  return report;
}

}  // namespace termes
