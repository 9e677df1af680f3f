#include "bfd/registry.hpp"

#include "bfd/bfd0.hpp"
#include "bfd/exact.hpp"
#include "bfd/planar.hpp"
#include "bfd/spanning_tree_bfd.hpp"
#include "termes/edge_csp.hpp"
#include "termes/location_csp.hpp"
#include "termes/sat_compiler.hpp"

namespace termes {

const CompilerRegistry& builtin_compilers() {
  static const CompilerRegistry registry = [] {
    CompilerRegistry r;
    // Each compiler module adds itself here, `exact` first.
    r.add(bfd::make_exact_compiler());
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
