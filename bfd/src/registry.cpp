#include "bfd/registry.hpp"

#include <stdexcept>
#include <utility>

#include "bfd/bfd0.hpp"
#include "bfd/greedy.hpp"
#include "bfd/planar.hpp"
#include "bfd/spanning_tree_bfd.hpp"
#include "termes/compilers/csp_models/edge_csp.hpp"
#include "termes/compilers/csp_models/location_csp.hpp"
#include "termes/compilers/exact/exact.hpp"
#include "termes/compilers/exact/sat_compiler.hpp"

namespace termes {

void CompilerRegistry::add(std::unique_ptr<Compiler> compiler) {
  if (find(compiler->name()))
    throw std::logic_error("compiler registered twice: " + compiler->name());
  // A declaration the help would show wrongly, or a default that check_options would refuse,
  // is a bug of the compiler: found at registration rather than by a user.
  const std::vector<CompilerOption>& options = compiler->declared_options();
  for (std::size_t k = 0; k < options.size(); ++k) {
    const CompilerOption& option = options[k];
    for (std::size_t j = 0; j < k; ++j)
      if (options[j].name == option.name)
        throw std::logic_error(compiler->name() + " declares the option " + option.name + " twice");
    CompileOptions with_default;
    with_default.parameters.emplace(option.name, option.default_value);
    try {
      check_options(*compiler, with_default);
    } catch (const std::invalid_argument& e) {
      throw std::logic_error(compiler->name() + ": the default of " + option.name +
                             " is refused: " + e.what());
    }
  }
  compilers_.push_back(std::move(compiler));
}

const Compiler* CompilerRegistry::find(std::string_view name) const {
  for (const auto& c : compilers_)
    if (c->name() == name) return c.get();
  return nullptr;
}

std::vector<const Compiler*> CompilerRegistry::compilers() const {
  std::vector<const Compiler*> out;
  for (const auto& c : compilers_) out.push_back(c.get());
  return out;
}

std::vector<std::string> CompilerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& c : compilers_) out.push_back(c->name());
  return out;
}

namespace {

// exact's greedy phases (termes/compilers/exact/exact.hpp).
GreedyDisassembly greedy_phase(bfd::GreedyPolicy policy) {
  return [policy](const Structure& s, const CompileOptions& o, std::vector<Index>* removal_order) {
    return bfd::greedy_disassembly(s, o, policy, removal_order);
  };
}

}  // namespace

const CompilerRegistry& builtin_compilers() {
  static const CompilerRegistry registry = [] {
    CompilerRegistry r;
    // Each compiler module adds itself here, `exact` first.
    r.add(make_exact_compiler({greedy_phase(bfd::GreedyPolicy::breadth_first),
                               greedy_phase(bfd::GreedyPolicy::farthest_from_start)}));
    r.add(make_sat_compiler());
    r.add(bfd::make_planar_bfd_compiler());
    r.add(bfd::make_spanning_tree_bfd_compiler());
    r.add(bfd::make_bfd0_compiler());
    r.add(make_location_csp_compiler());  // Sec. 5
    r.add(make_edge_csp_compiler());      // Sec. 4
    return r;
  }();
  return registry;
}

}  // namespace termes
