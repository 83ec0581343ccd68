// li-geometric and li-geometric-coulomb: Li, Liu & Cai (IEEE TRA 19(1), 2003)
// three hard-finger test, docs/algorithms.md section 2a. Both reduce the 3D grasp
// to the contact plane and run the exact planar test (planar_closure.hpp);
// they differ in the cone they cut with the plane:
//  - li-geometric: the m-edge friction polygon of the wrench conventions, so
//    that it decides the same model as lp-* and hull-* (interchangeable);
//  - li-geometric-coulomb: the true circular cone (the paper's model), with
//    the in-plane half-angle acos(cos(alpha) / cos(beta)) — note the cos(beta)
//    factor that one published implementation drops. Inscribed cones <= true
//    cone <= circumscribed cones, so it is bracketed by the polygonal tests.
#include "registered_tests.hpp"
#include "screening.hpp"

#include <inertigrasp/closure/planar_closure.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace inertigrasp::closure::detail {
namespace {

using wrench::Contact;

/// The contact plane: unit normal and an orthonormal in-plane frame.
struct ContactPlane {
  Eigen::Vector3d normal, e1, e2;
};

/// Nothing when the contacts are collinear (relative to their spread).
std::optional<ContactPlane> contact_plane(std::span<const Contact> c, double tolerance) {
  const Eigen::Vector3d a = c[1].position - c[0].position;
  const Eigen::Vector3d b = c[2].position - c[0].position;
  const Eigen::Vector3d p = a.cross(b);
  const double spread = std::max({a.squaredNorm(), b.squaredNorm(), (c[2].position - c[1].position).squaredNorm()});
  if (!(p.norm() > std::max(tolerance, 1e-12) * spread)) return std::nullopt;
  ContactPlane plane;
  plane.normal = p.normalized();
  plane.e1 = a.normalized();
  plane.e2 = plane.normal.cross(plane.e1);
  return plane;
}

Eigen::Vector2d in_plane(const ContactPlane& plane, const Eigen::Vector3d& v) {
  return {v.dot(plane.e1), v.dot(plane.e2)};
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Orders two in-plane rays of a wedge narrower than pi as (right, left).
void order_wedge(PlanarWedge& wedge, const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
  if (cross2(x, y) >= 0.0) {
    wedge.right = x;
    wedge.left = y;
  } else {
    wedge.right = y;
    wedge.left = x;
  }
}

/// The section of the polygonal cone (edges f_j, in cyclic order) with the
/// plane through its apex: the two rays where the plane crosses the cone's
/// facets. Nothing when the plane meets the open cone nowhere.
std::optional<std::array<Eigen::Vector3d, 2>> polygon_section(const Eigen::Matrix3Xd& edges,
                                                              const Eigen::Vector3d& p) {
  const Eigen::Index m = edges.cols();
  if (m < 3) return std::nullopt;  // a single ray (frictionless): no open section
  std::array<Eigen::Vector3d, 2> rays;
  int found = 0;
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Vector3d& f0 = edges.col(j);
    const Eigen::Vector3d& f1 = edges.col((j + 1) % m);
    const double g0 = f0.dot(p), g1 = f1.dot(p);
    // Zero counts as the positive side, so an edge lying in the plane is
    // found once, by the facet that leaves the positive side.
    if ((g0 >= 0.0) == (g1 >= 0.0)) continue;
    if (found == 2) return std::nullopt;  // cannot happen for a convex cone; refuse rather than guess
    rays[static_cast<std::size_t>(found++)] = std::abs(g1) * f0 + std::abs(g0) * f1;
  }
  if (found != 2) return std::nullopt;
  return rays;
}

class LiGeometric final : public ForceClosureTest {
 public:
  explicit LiGeometric(bool coulomb) : coulomb_(coulomb) {}

  std::string_view id() const override { return coulomb_ ? "li-geometric-coulomb" : "li-geometric"; }

  ClosureCapabilities capabilities() const override {
    ClosureCapabilities caps;
    caps.min_contacts = caps.max_contacts = 3;
    caps.frictionless = true;  // decided: a frictionless cone never cuts the plane in a wedge
    caps.hard_finger = true;
    caps.soft_finger = false;  // torsion adds moments the planar reduction ignores
    caps.exact = false;
    caps.summary = coulomb_ ? "Li, Liu & Cai 2003: true Coulomb cones cut with the contact plane, exact planar test"
                            : "Li, Liu & Cai 2003: m-edge friction polygons cut with the contact plane, exact planar test";
    return caps;
  }

  std::optional<std::string> why_not_applicable(std::span<const Contact> contacts) const override {
    if (auto mismatch = capability_mismatch(capabilities(), contacts)) return mismatch;
    for (const Contact& c : contacts)
      if (!c.position.allFinite()) return std::nullopt;  // the degenerate-input screen reports it
    if (!contact_plane(contacts, 1e-9)) return std::string("collinear contacts: no contact plane (use lp-margin)");
    return std::nullopt;
  }

 private:
  ClosureResult decide(std::span<const Contact> contacts, const ClosureOptions& options) const override {
    const auto plane = contact_plane(contacts, options.tolerance);
    if (!plane) return undecided(ClosureStatus::NotApplicable, "collinear contacts: no contact plane (use lp-margin)");
    std::array<PlanarWedge, 3> wedges;
    for (std::size_t i = 0; i < 3; ++i) {
      const Contact& c = contacts[i];
      wedges[i].position = in_plane(*plane, c.position - options.conventions.reference_point);
      const Eigen::Vector3d n = c.normal.normalized();
      if (coulomb_) {
        const double mu = c.model == wrench::ContactModel::Frictionless ? 0.0 : c.mu;
        const double s = n.dot(plane->normal);
        const auto half_angle = in_plane_half_angle(std::atan(mu), s);
        if (!half_angle) return not_cut(i);
        const Eigen::Vector2d u = in_plane(*plane, n - s * plane->normal).normalized();
        const Eigen::Rotation2Dd ccw(*half_angle);
        wedges[i].right = ccw.inverse() * u;
        wedges[i].left = ccw * u;
      } else {
        const auto rays = polygon_section(wrench::friction_cone_edges(c, options.conventions.cone), plane->normal);
        if (!rays) return not_cut(i);
        order_wedge(wedges[i], in_plane(*plane, (*rays)[0]), in_plane(*plane, (*rays)[1]));
      }
    }
    const PlanarClosure planar =
        planar_three_finger_closure(wedges, options.conventions.rho.value, options.tolerance);
    return decided(planar.force_closure, planar.slack,
                   planar.force_closure ? "" : "no equilibrium with forces strictly inside the in-plane wedges");
  }

  static ClosureResult not_cut(std::size_t i) {
    return decided(false, 0.0,
                   "contact " + std::to_string(i) +
                       ": its friction cone meets the contact plane only at the apex (normal too steep to the plane)");
  }

  bool coulomb_;
};

}  // namespace

const ForceClosureTest& li_geometric_test() {
  static const LiGeometric test(false);
  return test;
}

const ForceClosureTest& li_geometric_coulomb_test() {
  static const LiGeometric test(true);
  return test;
}

}  // namespace inertigrasp::closure::detail
