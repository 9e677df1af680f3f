#include "termes/compilers/exact/sat_solver.hpp"

#include <cadical.hpp>

namespace termes {

// Counts learned clauses (one per conflict) and asks the StopCondition whether to stop.
class SatSolver::Monitor final : public CaDiCaL::Terminator, public CaDiCaL::Learner {
 public:
  Monitor(StopCondition* stop, std::string phase) : stop_(stop), phase_(std::move(phase)) {}
  bool terminate() override {
    if (!stop_) return false;
    stop_->report(phase_, conflicts_, 0);
    return stop_->should_stop_now(conflicts_);
  }
  bool learning(int) override {
    ++conflicts_;
    return false;  // the clause itself is not wanted
  }
  void learn(int) override {}
  std::uint64_t conflicts() const { return conflicts_; }

 private:
  StopCondition* stop_;
  std::string phase_;
  std::uint64_t conflicts_ = 0;
};

SatSolver::SatSolver(StopCondition* stop, std::string phase)
    : solver_(std::make_unique<CaDiCaL::Solver>()),
      monitor_(std::make_unique<Monitor>(stop, std::move(phase))) {
  solver_->set("quiet", 1);  // a library never prints
  solver_->connect_terminator(monitor_.get());
  solver_->connect_learner(monitor_.get());
}

SatSolver::~SatSolver() {
  solver_->disconnect_terminator();
  solver_->disconnect_learner();
}

void SatSolver::add_clause(std::span<const Literal> clause) {
  for (const Literal l : clause) solver_->add(l);
  solver_->add(0);
}

void SatSolver::reserve(int variables) { solver_->reserve(variables); }

void SatSolver::set_phase(Literal literal) { solver_->phase(literal); }

bool SatSolver::set_option(const std::string& name, int value) {
  return CaDiCaL::Solver::is_valid_option(name.c_str()) && solver_->set(name.c_str(), value);
}

void SatSolver::limit_next_solve(int conflicts) { solver_->limit("conflicts", conflicts); }

bool SatSolver::configure(const std::string& name) {
  return CaDiCaL::Solver::is_valid_configuration(name.c_str()) && solver_->configure(name.c_str());
}

SatSolver::Outcome SatSolver::solve(std::span<const Literal> assumptions) {
  for (const Literal l : assumptions) solver_->assume(l);
  ++solve_calls_;
  switch (solver_->solve()) {
    case 10:
      return Outcome::satisfiable;
    case 20:
      return Outcome::unsatisfiable;
    default:
      return Outcome::stopped;
  }
}

bool SatSolver::value(Literal literal) const { return solver_->val(literal) > 0; }
bool SatSolver::failed(Literal assumption) const { return solver_->failed(assumption); }
std::uint64_t SatSolver::conflicts() const { return monitor_->conflicts(); }

}  // namespace termes
