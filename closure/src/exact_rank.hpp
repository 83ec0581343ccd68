// Exact rank of a wrench matrix (private), for the exact tests: the double
// entries are taken as exact binary fractions (CGAL::Gmpzf) and eliminated
// without division, so the rank has no tolerance.
#pragma once

#include <inertigrasp/wrench/primitive_wrenches.hpp>

namespace inertigrasp::closure::detail {

[[nodiscard]] int exact_wrench_rank(const wrench::WrenchMatrix& wrenches);

}  // namespace inertigrasp::closure::detail
