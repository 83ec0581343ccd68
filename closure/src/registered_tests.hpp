// The registered force-closure tests (private): each .cpp defines one
// stateless instance and exposes it here for the registry.
#pragma once

#include <inertigrasp/closure/force_closure.hpp>

namespace inertigrasp::closure::detail {

const ForceClosureTest& li_geometric_test();
const ForceClosureTest& li_geometric_coulomb_test();
const ForceClosureTest& nguyen_antipodal_test();
const ForceClosureTest& lp_margin_test();
const ForceClosureTest& lp_exact_test();
const ForceClosureTest& hull_qhull_test();
const ForceClosureTest& hull_exact_test();

}  // namespace inertigrasp::closure::detail
