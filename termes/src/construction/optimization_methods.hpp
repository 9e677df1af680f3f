// The two methods of optimization.hpp and the driver they share; internal to src/construction.
// They live in two libraries (termes/CMakeLists.txt): the projected gradient and the driver in
// optimization.cpp (termes_construction_quality, which exact links for its construction estimate,
// construction_quality.cpp), SLSQP and optimize_transition_probabilities, which can run it, in
// slsqp.cpp (termes_construction, the one library that links NLopt).
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include "termes/construction/optimization.hpp"

namespace termes::optimization_detail {

class Clock {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // True at most every 0.2 s.
  bool report_due() {
    const double now = seconds();
    if (now - last_report_ < 0.2) return false;
    last_report_ = now;
    return true;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_report_ = 0;
};

struct MethodOutcome {
  TransitionProbabilities transition;
  std::uint64_t iterations = 0;
  std::uint64_t evaluations = 0;
  std::string stop_reason;
};

// A method: from a feasible start to its last iterate (which the driver projects).
using Method = MethodOutcome (*)(const VisitingObjective& objective,
                                 const TransitionProbabilities& start,
                                 const OptimizationOptions& options, Clock& clock);

MethodOutcome run_projected_gradient(const VisitingObjective& objective,
                                     const TransitionProbabilities& start,
                                     const OptimizationOptions& options, Clock& clock);
MethodOutcome run_slsqp(const VisitingObjective& objective, const TransitionProbabilities& start,
                        const OptimizationOptions& options, Clock& clock);

// optimize_transition_probabilities with the given method (options.method is not looked at).
OptimizationResult optimize_with(Method method, const VisitingObjective& objective,
                                 std::span<const double> initial,
                                 const OptimizationOptions& options);

}  // namespace termes::optimization_detail
