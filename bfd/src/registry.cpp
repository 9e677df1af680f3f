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
