// CaDiCaL (Biere et al., Debian libcadical-dev) behind the small interface the face encoding
// needs: clauses in, incremental solving under assumptions, a model or a core out, stopped by
// the compiler's StopCondition through CaDiCaL's terminator callback. CaDiCaL itself stays
// out of this header (and out of every target that includes it).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "termes/compilers/compiler.hpp"
#include "termes/compilers/exact/map_sat_encoding.hpp"

namespace CaDiCaL {
class Solver;
}

namespace termes {

class SatSolver final : public ClauseSink {
 public:
  // `stop` (may be null) is polled while solving; its node count is the number of learned
  // clauses (conflicts) of this solver, and it receives progress reports as phase `phase`.
  explicit SatSolver(StopCondition* stop, std::string phase = "sat solve");
  ~SatSolver() override;
  SatSolver(const SatSolver&) = delete;
  SatSolver& operator=(const SatSolver&) = delete;

  void add_clause(std::span<const Literal> clause) override;
  // Announces the largest variable, so that CaDiCaL sizes its tables once instead of growing
  // them (which costs time and, at the moment of growing, twice the memory).
  void reserve(int variables);
  // The value the solver tries first for this literal's variable.
  void set_phase(Literal literal);
  // A CaDiCaL option (see `cadical --help`); false if the name is unknown.
  bool set_option(const std::string& name, int value);
  // A CaDiCaL configuration (default, plain, sat, unsat); false if unknown. Before any clause.
  bool configure(const std::string& name);

  // At most this many conflicts in the next solve() only (it then returns stopped).
  void limit_next_solve(int conflicts);

  enum class Outcome { satisfiable, unsatisfiable, stopped };
  Outcome solve(std::span<const Literal> assumptions = {});
  // After satisfiable: the model's value of a literal.
  bool value(Literal literal) const;
  // After unsatisfiable under assumptions: whether this assumption is in the core.
  bool failed(Literal assumption) const;

  std::uint64_t conflicts() const;
  std::uint64_t solve_calls() const { return solve_calls_; }

 private:
  class Monitor;
  std::unique_ptr<CaDiCaL::Solver> solver_;
  std::unique_ptr<Monitor> monitor_;
  std::uint64_t solve_calls_ = 0;
};

}  // namespace termes
