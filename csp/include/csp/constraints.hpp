#pragma once
// The constraints a csp::Model can hold.
//
//  * Binary constraints (on two variables): a predicate or a table of pairs. The kernel merges
//    all binary constraints on the same pair of variables and, for small domains, precomputes
//    bitset support tables, so that forward checking is one AND per word. They are propagated by
//    forward checking or by AC-3 (see csp::Propagation).
//  * Propagators (csp::Propagator): every other constraint. One protocol, after Gecode's
//    propagators: a wake condition (on a fixed variable, on any domain change, or once the
//    assignment is complete), propagate() returning a status that says whether the propagator
//    is at its fixpoint, and an optional undo hook for incremental state kept on the kernel's
//    trail (as OR-Tools' propagators untrail).
//  * Two conveniences built on that protocol: csp::PartialConstraint (told of each variable of
//    its scope as it gets fixed, told again when the search undoes it, may reject) and the
//    global checks of csp::Model::add_global (a predicate on complete assignments).

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "csp/domain_view.hpp"
#include "csp/variable.hpp"

namespace csp {

/// `allowed(value of x, value of y)` for a binary constraint on (x, y).
using BinaryPredicate = std::function<bool(Value, Value)>;

/// A binary constraint as declared in the model.
struct BinaryConstraint {
  enum class Form {
    predicate,        ///< `predicate(vx, vy)` says whether the pair is allowed
    allowed_pairs,    ///< exactly the pairs in `pairs` are allowed
    forbidden_pairs,  ///< every pair except those in `pairs` is allowed
  };

  std::string name;
  Variable x;
  Variable y;
  Form form = Form::predicate;
  BinaryPredicate predicate;                   // form == predicate
  std::vector<std::pair<Value, Value>> pairs;  // the table forms; sorted, no duplicates

  /// Whether (x = vx, y = vy) satisfies the constraint.
  bool allows(Value vx, Value vy) const;
};

/// When the kernel runs a propagator (Gecode calls this the propagation condition).
enum class PropagatorWake {
  on_fix,            ///< when a variable of the scope becomes fixed (forward-checking strength)
  on_domain_change,  ///< when any value is removed from a variable of the scope
  /// once every variable of the model is fixed, after everything else has reached its
  /// fixpoint (a check of complete assignments; the scope only counts for the degrees)
  on_complete,
};

/// What a run of Propagator::propagate reports (Gecode's ExecStatus).
enum class PropagationStatus {
  failed,  ///< no solution extends the current domains (ES_FAILED)
  /// the propagator is at its fixpoint: what it removed itself cannot give it more to remove,
  /// so its own removals do not wake it again (ES_FIX)
  fixpoint,
  /// run it again if its own removals woke it (ES_NOFIX): the safe answer for a propagator
  /// that is not idempotent
  not_fixpoint,
};

/// A constraint that removes values which cannot be part of a solution, and rejects domains
/// that no solution extends.
///
/// Contract with the kernel:
///  * propagate() runs once at the root (on_complete: once the assignment is complete) and then
///    whenever the wake condition holds for a variable of the scope. It removes values only
///    through the csp::Pruner (so that the search can undo them), returns `failed` when no
///    solution extends the current domains, and must fail on a complete assignment that violates
///    its constraint (it doubles as the checker of its constraint). It may run more often than
///    strictly needed, so it must be monotone.
///  * Pruner::next_fixed() hands out the variables of the scope fixed since the previous run,
///    in the order they got fixed (those fixed by this run's own removals included); what a run
///    does not take is dropped when it ends. This is what incremental propagators consume.
///  * Incremental state: record each change with Pruner::save_for_undo(token); when the search
///    backtracks above that point, undo(domains, token) is called, tokens in the exact reverse
///    order of their saving, with the domains as they were when the token was saved. When
///    Solver::solve returns every saved token has been undone, so the object is back in its
///    initial state. A run that fails must leave no unsaved change behind.
class Propagator {
 public:
  Propagator(std::string name, std::vector<Variable> scope, PropagatorWake wake)
      : name_(std::move(name)), scope_(std::move(scope)), wake_(wake) {}
  virtual ~Propagator() = default;
  Propagator(const Propagator&) = delete;
  Propagator& operator=(const Propagator&) = delete;

  const std::string& name() const noexcept { return name_; }
  std::span<const Variable> scope() const noexcept { return scope_; }
  PropagatorWake wake() const noexcept { return wake_; }

  virtual PropagationStatus propagate(Pruner& pruner) = 0;
  /// The undo hook (see the contract); only propagators that save tokens need it.
  virtual void undo(const DomainView& domains, std::uint64_t token) {
    static_cast<void>(domains), static_cast<void>(token);
  }

 private:
  std::string name_;
  std::vector<Variable> scope_;
  PropagatorWake wake_;
};

/// A propagator that only checks, one fixed variable at a time: for constraints checked
/// incrementally on partial assignments, such as "no cycle so far".
///
/// Contract (it is the propagator contract seen one variable at a time):
///  * on_assign(domains, x, v) is called once each time a variable x of the scope becomes fixed
///    to v (by a decision or by propagation), after x's domain is {v}. Return false to reject
///    the current partial assignment (the node fails).
///  * Every accepted call (returning true) is later matched by exactly one on_unassign(domains,
///    x, v) when the search undoes it; undo calls come in the exact reverse order of the accepted
///    on_assign calls, and x is still fixed to v during the call. A rejected call is never undone:
///    leave your state unchanged when you reject.
///  * When Solver::solve returns, every accepted call has been undone, so the object is back in
///    its initial state.
///  * Soundness: reject only partial assignments that no solution extends, and accept every
///    complete solution; the engine relies on it to enumerate exactly the solutions.
class PartialConstraint : public Propagator {
 public:
  PartialConstraint(std::string name, std::vector<Variable> scope)
      : Propagator(std::move(name), std::move(scope), PropagatorWake::on_fix) {}

  virtual bool on_assign(const DomainView& domains, Variable x, Value v) = 0;
  virtual void on_unassign(const DomainView& domains, Variable x, Value v) {
    static_cast<void>(domains), static_cast<void>(x), static_cast<void>(v);
  }

  /// Tells on_assign of every newly fixed variable; it never removes values, so it is always at
  /// its fixpoint.
  PropagationStatus propagate(Pruner& pruner) final;
  void undo(const DomainView& domains, std::uint64_t token) final;
};

/// A constraint checked once on each complete assignment (every variable fixed);
/// returns whether it is satisfied. Read values with `domains.value(x)`.
using GlobalCheck = std::function<bool(const DomainView& domains)>;

}  // namespace csp
