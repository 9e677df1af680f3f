#include "random_problems.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace csp_test {

void PartialCallLog::on_assign(const csp::DomainView& domains, csp::Variable x, csp::Value v,
                               bool was_accepted) {
  ++assign_calls;
  if (!domains.is_fixed(x) || domains.value(x) != v) contract_broken = true;
  if (was_accepted) accepted.emplace_back(x, v);
}

void PartialCallLog::on_unassign(const csp::DomainView& domains, csp::Variable x, csp::Value v) {
  ++undo_calls;
  if (accepted.empty() || accepted.back() != std::pair{x, v} || !domains.is_fixed(x) ||
      domains.value(x) != v)
    contract_broken = true;
  if (!accepted.empty()) accepted.pop_back();
}

bool RandomProblem::satisfies_non_binary(const csp::Solution& s) const {
  return std::all_of(
      checks.begin(), checks.end(), [&](const SolutionChecker& c) { return c(s); });
}

bool RandomProblem::partial_contracts_kept() const {
  return std::all_of(
      partial_logs.begin(), partial_logs.end(),
      [](const auto& log) {
        return !log->contract_broken && log->accepted.empty() &&
               log->assign_calls >= log->undo_calls;
      });
}

namespace {

// At most `limit` variables of the scope take `value`; rejects as soon as one more does.
class AtMostCount final : public csp::PartialConstraint {
 public:
  AtMostCount(std::vector<csp::Variable> scope, csp::Value value, int limit,
              std::shared_ptr<PartialCallLog> log)
      : PartialConstraint("at-most-count", std::move(scope)),
        value_(value),
        limit_(limit),
        log_(std::move(log)) {}

  bool on_assign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    const bool accept = v != value_ || count_ < limit_;
    if (accept && v == value_) ++count_;
    log_->on_assign(domains, x, v, accept);
    return accept;
  }
  void on_unassign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    if (v == value_) --count_;
    log_->on_unassign(domains, x, v);
  }

 private:
  csp::Value value_;
  int limit_;
  int count_ = 0;
  std::shared_ptr<PartialCallLog> log_;
};

// The variables of the scope take pairwise different values (checked as they get fixed).
class AllDifferentSoFar final : public csp::PartialConstraint {
 public:
  AllDifferentSoFar(std::vector<csp::Variable> scope, std::shared_ptr<PartialCallLog> log)
      : PartialConstraint("all-different", std::move(scope)), log_(std::move(log)) {}

  bool on_assign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    const bool accept = taken_[v] == 0;
    if (accept) ++taken_[v];
    log_->on_assign(domains, x, v, accept);
    return accept;
  }
  void on_unassign(const csp::DomainView& domains, csp::Variable x, csp::Value v) override {
    --taken_[v];
    log_->on_unassign(domains, x, v);
  }

 private:
  std::map<csp::Value, int> taken_;
  std::shared_ptr<PartialCallLog> log_;
};

// sum(scope) <= bound, by bounds reasoning: each variable is at most bound - (sum of the other
// minima).
class SumAtMost final : public csp::Propagator {
 public:
  SumAtMost(std::vector<csp::Variable> scope, std::int64_t bound, csp::PropagatorWake wake)
      : Propagator("sum-at-most", std::move(scope), wake), bound_(bound) {}

  // Idempotent: lowering maxima leaves the minima, hence the bounds, unchanged.
  csp::PropagationStatus propagate(csp::Pruner& pruner) override {
    std::int64_t minima = 0;
    for (const csp::Variable x : scope()) minima += pruner.domains().min(x);
    if (minima > bound_) return csp::PropagationStatus::failed;
    for (const csp::Variable x : scope()) {
      const std::int64_t highest = bound_ - (minima - pruner.domains().min(x));
      if (highest < pruner.domains().max(x) &&
          !pruner.remove_above(x, static_cast<csp::Value>(highest)))
        return csp::PropagationStatus::failed;
    }
    return csp::PropagationStatus::fixpoint;
  }

 private:
  std::int64_t bound_;
};

std::uint64_t mix(std::uint64_t seed, csp::Value a, csp::Value b) {
  std::uint64_t h = seed ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) ^
                    static_cast<std::uint32_t>(b);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  return h ^ (h >> 33);
}

int uniform(std::mt19937& random, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(random);
}

std::vector<csp::Variable> random_scope(std::mt19937& random, std::size_t variable_count) {
  std::vector<csp::Variable> scope;
  for (std::uint32_t var = 0; var < variable_count; ++var)
    if (uniform(random, 0, 1) == 1) scope.push_back(csp::Variable{var});
  if (scope.empty()) {
    scope.push_back(csp::Variable{
        static_cast<std::uint32_t>(uniform(random, 0, static_cast<int>(variable_count) - 1))});
  }
  return scope;
}

std::vector<csp::Value> scope_values(const std::vector<csp::Variable>& scope,
                                     const csp::Solution& s) {
  std::vector<csp::Value> values;
  for (const csp::Variable x : scope) values.push_back(s[x.index]);
  return values;
}

void add_random_variable(std::mt19937& random, csp::Model& model) {
  std::string name = "v";  // not "v" + ...: GCC 12 -Wrestrict false positive
  name += std::to_string(model.variable_count());
  if (uniform(random, 0, 9) < 7) {
    const int low = uniform(random, -3, 3);
    model.add_variable(name, low, low + uniform(random, 0, 3));
  } else {  // wide and sparse: several bitset words
    std::vector<csp::Value> values;
    const int count = uniform(random, 1, 3);
    for (int i = 0; i < count; ++i) values.push_back(uniform(random, 0, 300));
    model.add_variable(name, values);
  }
}

void add_random_binary(std::mt19937& random, csp::Model& model) {
  const auto count = static_cast<int>(model.variable_count());
  const csp::Variable x{static_cast<std::uint32_t>(uniform(random, 0, count - 1))};
  const csp::Variable y =
      uniform(random, 0, 9) == 0
          ? x
          : csp::Variable{static_cast<std::uint32_t>(uniform(random, 0, count - 1))};
  const int density = uniform(random, 40, 90);
  const std::uint64_t seed = random();
  const auto allowed = [seed, density](csp::Value a, csp::Value b) {
    return static_cast<int>(mix(seed, a, b) % 100) < density;
  };
  switch (uniform(random, 0, 2)) {
    case 0:
      model.add_binary(x, y, allowed, "random-predicate");
      break;
    case 1:
    case 2: {
      const bool allowed_form = uniform(random, 0, 1) == 0;
      std::vector<std::pair<csp::Value, csp::Value>> pairs;
      for (const csp::Value a : model.initial_values(x)) {
        for (const csp::Value b : model.initial_values(y))
          if (allowed(a, b) == allowed_form) pairs.emplace_back(a, b);
      }
      if (allowed_form)
        model.add_allowed_pairs(x, y, pairs, "random-allowed-table");
      else
        model.add_forbidden_pairs(x, y, pairs, "random-forbidden-table");
      break;
    }
  }
}

}  // namespace

RandomProblem make_random_problem(std::mt19937& random) {
  RandomProblem problem;
  csp::Model& model = problem.model;
  const int variables = uniform(random, 1, 6);
  for (int i = 0; i < variables; ++i) add_random_variable(random, model);
  const int binaries = uniform(random, 0, 2 * variables);
  for (int i = 0; i < binaries; ++i) add_random_binary(random, model);
  const std::size_t n = model.variable_count();

  if (uniform(random, 0, 2) == 0) {
    const std::vector<csp::Variable> scope = random_scope(random, n);
    const csp::Value value = model.initial_values(scope[0]).front();
    const int limit = uniform(random, 0, 2);
    auto log = std::make_shared<PartialCallLog>();
    model.add_partial(std::make_unique<AtMostCount>(scope, value, limit, log));
    problem.partial_logs.push_back(log);
    problem.checks.push_back([scope, value, limit](const csp::Solution& s) {
      const std::vector<csp::Value> values = scope_values(scope, s);
      return std::count(values.begin(), values.end(), value) <= limit;
    });
  }
  if (uniform(random, 0, 2) == 0) {
    const std::vector<csp::Variable> scope = random_scope(random, n);
    auto log = std::make_shared<PartialCallLog>();
    model.add_partial(std::make_unique<AllDifferentSoFar>(scope, log));
    problem.partial_logs.push_back(log);
    problem.checks.push_back([scope](const csp::Solution& s) {
      std::vector<csp::Value> values = scope_values(scope, s);
      std::sort(values.begin(), values.end());
      return std::adjacent_find(values.begin(), values.end()) == values.end();
    });
  }
  if (uniform(random, 0, 2) == 0) {
    const int modulus = uniform(random, 2, 3);
    const int remainder = uniform(random, 0, modulus - 1);
    const auto holds = [modulus, remainder](const csp::Solution& s) {
      const std::int64_t sum = std::accumulate(s.begin(), s.end(), std::int64_t{0});
      return ((sum % modulus) + modulus) % modulus == remainder;
    };
    model.add_global("sum-modulo", [holds](const csp::DomainView& domains) {
      return holds(read_assignment(domains));
    });
    problem.checks.push_back(holds);
  }
  if (uniform(random, 0, 2) == 0) {
    const std::vector<csp::Variable> scope = random_scope(random, n);
    std::int64_t low = 0;
    std::int64_t high = 0;
    for (const csp::Variable x : scope) {
      low += model.initial_values(x).front();
      high += model.initial_values(x).back();
    }
    const std::int64_t bound = std::uniform_int_distribution<std::int64_t>(low, high)(random);
    const csp::PropagatorWake wake = uniform(random, 0, 1) == 0
                                         ? csp::PropagatorWake::on_fix
                                         : csp::PropagatorWake::on_domain_change;
    model.add_propagator(std::make_unique<SumAtMost>(scope, bound, wake));
    problem.checks.push_back([scope, bound](const csp::Solution& s) {
      const std::vector<csp::Value> values = scope_values(scope, s);
      return std::accumulate(values.begin(), values.end(), std::int64_t{0}) <= bound;
    });
  }
  return problem;
}

}  // namespace csp_test
