#include <inertigrasp/closure/planar_closure.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace inertigrasp::closure {

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

PlanarClosure planar_three_finger_closure(const std::array<PlanarWedge, 3>& wedges, double rho, double tolerance) {
  // Unit-force boundary wrenches (fx, fy, tau / rho) of the three wedges.
  std::array<Eigen::Vector3d, 6> w;
  for (int i = 0; i < 3; ++i) {
    const PlanarWedge& wedge = wedges[static_cast<std::size_t>(i)];
    int k = 2 * i;
    for (const Eigen::Vector2d* ray : {&wedge.right, &wedge.left}) {
      const Eigen::Vector2d f = ray->normalized();
      w[static_cast<std::size_t>(k++)] = Eigen::Vector3d(f.x(), f.y(), cross2(wedge.position, f) / rho);
    }
  }

  // A degenerate (empty) open wedge has parallel boundary rays: no force can
  // lie strictly inside it.
  for (const PlanarWedge& wedge : wedges)
    if (!(cross2(wedge.right.normalized(), wedge.left.normalized()) > tolerance)) return {false, 0.0};

  // The set positively spans R^3 iff no candidate normal u = w_a x w_b has all
  // wrenches on one side; the slack is the worse side's best overshoot.
  double slack = std::numeric_limits<double>::infinity();
  bool any_candidate = false;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      Eigen::Vector3d u = w[a].cross(w[b]);
      const double length = u.norm();
      if (length <= 1e-12 * w[a].norm() * w[b].norm()) continue;  // parallel pair: no plane
      u /= length;
      double above = -std::numeric_limits<double>::infinity();
      double below = -std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& wk : w) {
        const double d = wk.dot(u);
        above = std::max(above, d);
        below = std::max(below, -d);
      }
      any_candidate = true;
      slack = std::min(slack, std::min(above, below));
    }
  if (!any_candidate) return {false, 0.0};  // rank <= 1
  return {slack > tolerance, slack};
}

std::optional<double> in_plane_half_angle(double alpha, double sin_beta) {
  const double s = std::abs(sin_beta);
  if (!(s < std::sin(alpha))) return std::nullopt;
  // The cone {x : angle(x, n) <= alpha} cut by a plane at angle beta to its
  // axis: in-plane direction u at angle a from the projected axis satisfies
  // cos(angle) = cos(beta) cos(a), so the boundary is cos(a) = cos(alpha)/cos(beta).
  const double cos_beta = std::sqrt(1.0 - s * s);
  return std::acos(std::min(1.0, std::cos(alpha) / cos_beta));
}

}  // namespace inertigrasp::closure
