// hull-qhull and hull-exact: force closure as "the origin is strictly inside
// the convex hull of the primitive wrenches" (docs/algorithms.md section 3, hull
// containment), on wrench/'s hulls: qhull_r in double, and CGAL's Epeck_d
// triangulation whose origin-inside decision is exact. The margin is the
// smallest facet offset, the Ferrari-Canny Q1 of the conventions used.
// Rank-deficient wrench sets (which make qhull fail with "initial simplex is
// flat") are caught by the hulls' shared precheck and reported as Decided,
// not FC, with the reason.
#include "registered_tests.hpp"
#include "screening.hpp"

#include <inertigrasp/wrench/wrench_hull.hpp>

#include <sstream>

namespace inertigrasp::closure::detail {
namespace {

using wrench::Contact;

class HullContainment final : public ForceClosureTest {
 public:
  explicit HullContainment(bool exact) : exact_(exact) {}

  std::string_view id() const override { return exact_ ? "hull-exact" : "hull-qhull"; }

  ClosureCapabilities capabilities() const override {
    ClosureCapabilities caps;
    caps.min_contacts = 2;
    // The 6-D hull has O(K^3) facets: beyond these counts (at m = 8) it takes
    // seconds (qhull) or minutes (exact).
    caps.max_contacts = exact_ ? 6 : 12;
    caps.frictionless = caps.hard_finger = caps.soft_finger = true;
    caps.exact = exact_;
    caps.summary = exact_ ? "origin strictly inside conv(W): CGAL Epeck_d triangulation, exact decision"
                          : "origin strictly inside conv(W): qhull_r, double precision";
    return caps;
  }

 private:
  ClosureResult decide(std::span<const Contact> contacts, const ClosureOptions& options) const override {
    const wrench::WrenchSet set = wrench::primitive_wrenches(contacts, options.conventions);
    const wrench::WrenchHull hull =
        exact_ ? wrench::wrench_hull_exact(set.wrenches) : wrench::wrench_hull_qhull(set.wrenches);
    switch (hull.status) {
      case wrench::HullStatus::RankDeficient:
        return decided(false, 0.0, "no full-dimensional wrench hull (rank " + std::to_string(hull.rank) + "): " +
                                       hull.reason);
      case wrench::HullStatus::Failed: return undecided(ClosureStatus::Failed, "hull: " + hull.reason);
      case wrench::HullStatus::Ok: break;
    }
    const bool inside = exact_ ? hull.origin_strictly_inside : hull.min_offset > options.tolerance;
    if (inside) return decided(true, hull.min_offset);
    std::ostringstream out;
    out << "the origin is not strictly inside the wrench hull (smallest facet offset " << hull.min_offset << ")";
    return decided(false, hull.min_offset, out.str());
  }

  bool exact_;
};

}  // namespace

const ForceClosureTest& hull_qhull_test() {
  static const HullContainment test(false);
  return test;
}

const ForceClosureTest& hull_exact_test() {
  static const HullContainment test(true);
  return test;
}

}  // namespace inertigrasp::closure::detail
