// nguyen-antipodal: Nguyen's two-finger test (IJRR 7(3), 1988; docs/algorithms.md
// section 2). Two contacts are FC iff the segment between them lies strictly
// inside both friction cones (oriented: c2 - c1 inside the cone at c1, c1 - c2
// inside the cone at c2; Dex-Net's absolute-value variant ignores the
// orientation and is wrong for oriented meshes) AND the moment about the line
// through them can be resisted, which in 3D needs torsional friction.
//
// Contact models, as decided here (all status Decided):
//  - two hard fingers or frictionless contacts in 3D: never FC (no moment
//    about the contact line; wrench rank 5), margin 0;
//  - at least one soft finger with torsional_mu > 0: FC iff the oriented
//    segment condition holds. The cones are the m-edge polygons of the
//    wrench conventions (so the answer matches lp-* on the same model); the
//    margin is the smallest sine of the angle between the segment and a cone
//    facet plane, > 0 inside.
// Known, bounded difference (tests/closure/differential_test.cpp; counts in
// docs/performance.md, "Agreement figures"): wrench/ models a soft finger
// linearly (torsion up to torsional_mu times the normal force), and with that
// model torsion can also balance a slightly off-line squeeze, so the exact LP
// finds a few FC pairs that the segment condition misses, all with a small
// LP margin t* (proportional to torsional_mu) and none at a negligible
// torsional_mu. Nguyen's condition is therefore sufficient (never a false FC)
// but conservative.
// Planar (2D) grasps are not modelled by wrench/ and are not handled here.
#include "registered_tests.hpp"
#include "screening.hpp"

#include <inertigrasp/wrench/friction_cone.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace inertigrasp::closure::detail {
namespace {

using wrench::Contact;
using wrench::ContactModel;

/// Smallest sine of the angle between unit direction d and the facet planes
/// of the polygonal cone (> 0 iff d is strictly inside); -1 for a single ray.
double inside_polygon_cone(const Eigen::Matrix3Xd& edges, const Eigen::Vector3d& d) {
  const Eigen::Index m = edges.cols();
  if (m < 3) return -1.0;
  double worst = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < m; ++j) {
    // Edges run counterclockwise about the normal, so f_j x f_j+1 points into the cone.
    const Eigen::Vector3d inward = edges.col(j).cross(edges.col((j + 1) % m)).normalized();
    worst = std::min(worst, inward.dot(d));
  }
  return worst;
}

class NguyenAntipodal final : public ForceClosureTest {
 public:
  std::string_view id() const override { return "nguyen-antipodal"; }

  ClosureCapabilities capabilities() const override {
    ClosureCapabilities caps;
    caps.min_contacts = caps.max_contacts = 2;
    caps.frictionless = true;  // decided: never FC
    caps.hard_finger = true;   // decided: two hard contacts in 3D are never FC
    caps.soft_finger = true;
    caps.exact = false;
    caps.summary = "Nguyen 1988: segment strictly inside both (polygonal) cones, with torsional friction";
    return caps;
  }

 private:
  ClosureResult decide(std::span<const Contact> c, const ClosureOptions& options) const override {
    const bool torsion = std::any_of(c.begin(), c.end(), [](const Contact& k) {
      return k.model == ContactModel::SoftFinger && k.torsional_mu > 0.0;
    });
    if (!torsion)
      return decided(false, 0.0,
                     "two contacts without torsional friction cannot resist a moment about the line "
                     "through them (wrench rank 5)");
    const Eigen::Vector3d d = (c[1].position - c[0].position).normalized();
    const double inside0 = inside_polygon_cone(wrench::friction_cone_edges(c[0], options.conventions.cone), d);
    const double inside1 = inside_polygon_cone(wrench::friction_cone_edges(c[1], options.conventions.cone), -d);
    const double margin = std::min(inside0, inside1);
    if (margin > options.tolerance) return decided(true, margin);
    return decided(false, margin,
                   std::string("the segment between the contacts is not strictly inside the friction cone at contact ") +
                       (inside0 <= inside1 ? "0" : "1"));
  }
};

}  // namespace

const ForceClosureTest& nguyen_antipodal_test() {
  static const NguyenAntipodal test;
  return test;
}

}  // namespace inertigrasp::closure::detail
