#include "test_support.hpp"

#include <algorithm>

namespace csp_test {

csp::SolveOptions Configuration::options() const {
  csp::SolveOptions options;
  options.propagation = propagation;
  options.variable_order = ordering;
  options.branching = branching;
  options.value_order = values;
  options.root_arc_consistency = root_arc_consistency;
  return options;
}

std::string Configuration::describe() const {
  return std::string(csp::to_string(propagation)) + "/" + std::string(csp::to_string(ordering)) +
         "/" + std::string(csp::to_string(branching)) + "/" + std::string(csp::to_string(values)) +
         (root_arc_consistency ? "/root-ac" : "");
}

std::vector<Configuration> all_configurations(bool with_value_orders) {
  std::vector<csp::ValueOrder> value_orders = {csp::ValueOrder::ascending};
  if (with_value_orders) {
    value_orders.push_back(csp::ValueOrder::descending);
    value_orders.push_back(csp::ValueOrder::least_constraining);
  }
  std::vector<Configuration> configurations;
  for (const csp::Propagation propagation :
       {csp::Propagation::forward_checking, csp::Propagation::arc_consistency}) {
    for (const csp::VariableOrder ordering :
         {csp::VariableOrder::input, csp::VariableOrder::smallest_domain,
          csp::VariableOrder::domain_over_degree}) {
      for (const csp::Branching branching : {csp::Branching::binary, csp::Branching::d_way})
        for (const csp::ValueOrder values : value_orders)
          configurations.push_back({propagation, ordering, branching, values, false});
    }
  }
  configurations.push_back({csp::Propagation::forward_checking, csp::VariableOrder::input,
                            csp::Branching::binary, csp::ValueOrder::ascending, true});
  configurations.push_back({csp::Propagation::forward_checking, csp::VariableOrder::smallest_domain,
                            csp::Branching::d_way, csp::ValueOrder::ascending, true});
  return configurations;
}

std::vector<csp::Solution> brute_force_solutions(const csp::Model& model,
                                                 const SolutionChecker& extra_check) {
  const std::size_t count = model.variable_count();
  std::vector<std::vector<csp::Value>> domains;
  for (std::uint32_t var = 0; var < count; ++var)
    domains.push_back(model.initial_values(csp::Variable{var}));
  std::vector<csp::Solution> solutions;
  std::vector<std::size_t> digit(count, 0);
  csp::Solution assignment(count);
  while (true) {
    for (std::size_t var = 0; var < count; ++var) assignment[var] = domains[var][digit[var]];
    const bool binary_ok =
        std::all_of(model.binary_constraints().begin(), model.binary_constraints().end(),
                    [&](const csp::BinaryConstraint& c) {
                      return c.allows(assignment[c.x.index], assignment[c.y.index]);
                    });
    if (binary_ok && (!extra_check || extra_check(assignment))) solutions.push_back(assignment);
    std::size_t position = count;  // odometer, last variable fastest
    while (position > 0 && ++digit[position - 1] == domains[position - 1].size())
      digit[--position] = 0;
    if (position == 0) break;
  }
  return solutions;
}

std::vector<csp::Solution> sorted_solutions(csp::Model& model, csp::SolveOptions options,
                                            csp::Statistics* statistics) {
  csp::SolveResult result = csp::find_all(model, options);
  if (statistics != nullptr) *statistics = result.statistics;
  std::sort(result.solutions.begin(), result.solutions.end());
  return result.solutions;
}

csp::Solution read_assignment(const csp::DomainView& domains) {
  csp::Solution values(domains.variable_count());
  for (std::uint32_t var = 0; var < values.size(); ++var)
    values[var] = domains.value(csp::Variable{var});
  return values;
}

}  // namespace csp_test
