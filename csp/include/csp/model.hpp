#pragma once
// csp::Model: the declarative description of a constraint satisfaction problem.
// A model is built once, then solved (possibly several times) by a csp::Solver.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "csp/constraints.hpp"
#include "csp/variable.hpp"

namespace csp {

/// Variables with finite integer domains and the constraints on them.
/// Errors in declarations (empty domain, unknown variable, ...) throw std::invalid_argument with
/// a message naming the variable or constraint.
class Model {
 public:
  /// Largest allowed difference max - min + 1 of a domain (its bitset holds that many bits).
  static constexpr std::int64_t max_domain_span = std::int64_t{1} << 24;

  /// Reserves room for this many variables and binary constraints in total (saves time and
  /// memory when building models of 10^5..10^6 variables).
  void reserve(std::size_t variables, std::size_t binary_constraints);

  /// Declares a variable with domain {min, min+1, ..., max}.
  Variable add_variable(std::string name, Value min, Value max);
  /// Declares a variable with the given domain (any order, duplicates ignored, not empty).
  Variable add_variable(std::string name, std::vector<Value> values);
  /// Declares `count` variables named "<prefix>[0]", "<prefix>[1]", ... with domain min..max.
  std::vector<Variable> add_variables(std::string_view prefix, std::size_t count, Value min,
                                      Value max);

  /// Binary constraint: (x, y) must satisfy `allowed(vx, vy)`. With x == y it is a unary
  /// constraint `allowed(v, v)` applied to the initial domain.
  void add_binary(Variable x, Variable y, BinaryPredicate allowed, std::string name = {});
  /// Table constraints: (x, y) must be one of `pairs` / none of `pairs`.
  void add_allowed_pairs(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                         std::string name = {});
  void add_forbidden_pairs(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                           std::string name = {});
  /// Propagator; the model owns it. Returns it so the caller can inspect it later.
  Propagator& add_propagator(std::unique_ptr<Propagator> propagator);
  /// A partial constraint is a propagator (woken on fix); this returns it as what it is.
  PartialConstraint& add_partial(std::unique_ptr<PartialConstraint> constraint);
  /// Global constraint checked on complete assignments: a propagator woken on_complete whose
  /// run fails when `is_satisfied` is false.
  void add_global(std::string name, GlobalCheck is_satisfied);

  // ---- Read access (used by the solver, handy for diagnostics and brute-force checkers). ----
  struct VariableDeclaration {
    std::string name;
    Value min = 0;
    Value max = 0;
    std::vector<Value> sparse_values;  // ascending; empty when the domain is all of min..max
  };

  std::size_t variable_count() const noexcept { return variables_.size(); }
  const std::string& name(Variable x) const { return declaration(x).name; }
  const VariableDeclaration& declaration(Variable x) const;
  /// Initial domain of `x`, ascending.
  std::vector<Value> initial_values(Variable x) const;
  const std::vector<BinaryConstraint>& binary_constraints() const noexcept { return binary_; }
  /// Every propagator, in the order of declaration (partial and global constraints included).
  const std::vector<std::unique_ptr<Propagator>>& propagators() const noexcept {
    return propagators_;
  }
  /// Number of constraints (binary ones and propagators; global checks have an empty scope)
  /// whose scope contains `x`, counting a
  /// variable repeated in one scope once per occurrence. Used by the dom/deg ordering.
  std::uint32_t degree(Variable x) const { return degrees_.at(x.index); }

 private:
  void check_declared(Variable x, std::string_view what) const;
  void add_binary_constraint(BinaryConstraint constraint);
  void add_table(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                 BinaryConstraint::Form form, std::string name);
  void count_scope(std::span<const Variable> scope, std::string_view what);

  std::vector<VariableDeclaration> variables_;
  std::vector<std::uint32_t> degrees_;
  std::vector<BinaryConstraint> binary_;
  std::vector<std::unique_ptr<Propagator>> propagators_;
};

}  // namespace csp
