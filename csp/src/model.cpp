#include "csp/model.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace csp {

namespace {

std::string describe(const std::string& name, std::string_view kind) {
  return name.empty() ? std::string(kind) : std::string(kind) + " '" + name + "'";
}

}  // namespace

bool BinaryConstraint::allows(Value vx, Value vy) const {
  switch (form) {
    case Form::predicate:
      return predicate(vx, vy);
    case Form::allowed_pairs:
      return std::binary_search(pairs.begin(), pairs.end(), std::pair{vx, vy});
    case Form::forbidden_pairs:
      return !std::binary_search(pairs.begin(), pairs.end(), std::pair{vx, vy});
  }
  return false;
}

void Model::reserve(std::size_t variables, std::size_t binary_constraints) {
  variables_.reserve(variables);
  degrees_.reserve(variables);
  binary_.reserve(binary_constraints);
}

Variable Model::add_variable(std::string name, Value min, Value max) {
  if (min > max) {
    throw std::invalid_argument("Model::add_variable: variable '" + name +
                                "' has an empty domain " + std::to_string(min) + ".." +
                                std::to_string(max) + " (expected min <= max)");
  }
  if (std::int64_t{max} - std::int64_t{min} + 1 > max_domain_span) {
    throw std::invalid_argument("Model::add_variable: variable '" + name + "' has domain " +
                                std::to_string(min) + ".." + std::to_string(max) +
                                ", wider than the supported span of " +
                                std::to_string(max_domain_span) + " values");
  }
  const Variable x{static_cast<std::uint32_t>(variables_.size())};
  variables_.push_back({std::move(name), min, max, {}});
  degrees_.push_back(0);
  return x;
}

Variable Model::add_variable(std::string name, std::vector<Value> values) {
  if (values.empty()) {
    throw std::invalid_argument("Model::add_variable: variable '" + name +
                                "' has an empty list of values (expected at least one)");
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  const Variable x = add_variable(std::move(name), values.front(), values.back());
  if (static_cast<std::int64_t>(values.size()) !=
      std::int64_t{values.back()} - std::int64_t{values.front()} + 1)
    variables_.back().sparse_values = std::move(values);
  return x;
}

std::vector<Variable> Model::add_variables(std::string_view prefix, std::size_t count, Value min,
                                           Value max) {
  std::vector<Variable> added;
  added.reserve(count);
  variables_.reserve(variables_.size() + count);
  degrees_.reserve(degrees_.size() + count);
  for (std::size_t i = 0; i < count; ++i)
    added.push_back(add_variable(std::string(prefix) + "[" + std::to_string(i) + "]", min, max));
  return added;
}

const Model::VariableDeclaration& Model::declaration(Variable x) const {
  check_declared(x, "Model::declaration");
  return variables_[x.index];
}

std::vector<Value> Model::initial_values(Variable x) const {
  const VariableDeclaration& declared = declaration(x);
  if (!declared.sparse_values.empty()) return declared.sparse_values;
  std::vector<Value> values;
  values.reserve(static_cast<std::size_t>(std::int64_t{declared.max} - declared.min + 1));
  for (std::int64_t v = declared.min; v <= declared.max; ++v)
    values.push_back(static_cast<Value>(v));
  return values;
}

void Model::check_declared(Variable x, std::string_view what) const {
  if (x.index >= variables_.size()) {
    throw std::invalid_argument(std::string(what) + ": variable index " + std::to_string(x.index) +
                                " is not declared (the model has " +
                                std::to_string(variables_.size()) + " variables)");
  }
}

void Model::count_scope(std::span<const Variable> scope, std::string_view what) {
  for (const Variable x : scope) check_declared(x, what);
  for (const Variable x : scope) ++degrees_[x.index];
}

void Model::add_binary_constraint(BinaryConstraint constraint) {
  const std::string what = "Model: binary " + describe(constraint.name, "constraint");
  const Variable scope[] = {constraint.x, constraint.y};
  count_scope(scope, what);
  binary_.push_back(std::move(constraint));
}

void Model::add_binary(Variable x, Variable y, BinaryPredicate allowed, std::string name) {
  if (!allowed) {
    throw std::invalid_argument("Model::add_binary: " + describe(name, "constraint") +
                                " has an empty predicate");
  }
  add_binary_constraint(
      {std::move(name), x, y, BinaryConstraint::Form::predicate, std::move(allowed), {}});
}

void Model::add_table(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                      BinaryConstraint::Form form, std::string name) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  add_binary_constraint({std::move(name), x, y, form, {}, std::move(pairs)});
}

void Model::add_allowed_pairs(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                              std::string name) {
  add_table(x, y, std::move(pairs), BinaryConstraint::Form::allowed_pairs, std::move(name));
}

void Model::add_forbidden_pairs(Variable x, Variable y, std::vector<std::pair<Value, Value>> pairs,
                                std::string name) {
  add_table(x, y, std::move(pairs), BinaryConstraint::Form::forbidden_pairs, std::move(name));
}

Propagator& Model::add_propagator(std::unique_ptr<Propagator> propagator) {
  if (!propagator) throw std::invalid_argument("Model::add_propagator: null propagator");
  count_scope(propagator->scope(),
              "Model::add_propagator: " + describe(propagator->name(), "propagator"));
  propagators_.push_back(std::move(propagator));
  return *propagators_.back();
}

PartialConstraint& Model::add_partial(std::unique_ptr<PartialConstraint> constraint) {
  if (!constraint) throw std::invalid_argument("Model::add_partial: null constraint");
  PartialConstraint& added = *constraint;
  add_propagator(std::move(constraint));
  return added;
}

namespace {

// A global check as a propagator: run once on each complete assignment.
class GlobalCheckPropagator final : public Propagator {
 public:
  GlobalCheckPropagator(std::string name, GlobalCheck is_satisfied)
      : Propagator(std::move(name), {}, PropagatorWake::on_complete),
        is_satisfied_(std::move(is_satisfied)) {}

  PropagationStatus propagate(Pruner& pruner) override {
    return is_satisfied_(pruner.domains()) ? PropagationStatus::fixpoint
                                           : PropagationStatus::failed;
  }

 private:
  GlobalCheck is_satisfied_;
};

}  // namespace

void Model::add_global(std::string name, GlobalCheck is_satisfied) {
  if (!is_satisfied) {
    throw std::invalid_argument("Model::add_global: " + describe(name, "global constraint") +
                                " has an empty check");
  }
  add_propagator(std::make_unique<GlobalCheckPropagator>(std::move(name), std::move(is_satisfied)));
}

}  // namespace csp
