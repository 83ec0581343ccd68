// Q1 from CGAL's exact wrench hull (Epeck_d), the referee the qhull and fast
// implementations are tested against. The CGAL code itself lives in
// wrench/src/wrench_hull_exact.cpp, so this file compiles in a second.
#include <inertigrasp/quality/epsilon.hpp>

namespace inertigrasp::quality {

EpsilonResult epsilon_l1_exact(const wrench::WrenchMatrix& w) { return epsilon_from_hull(wrench::wrench_hull_exact(w)); }

}  // namespace inertigrasp::quality
