// The planar building blocks of Li, Liu & Cai's three-finger test (IEEE TRA
// 19(1), 2003; docs/algorithms.md, section 2a), public so that tests can check
// each step against closed forms.
//
// Three hard contacts with friction can only be in equilibrium with forces in
// the plane of the contacts (the moment about the line through two contacts
// must vanish), so a 3D grasp is FC iff every friction cone meets that plane
// in a proper wedge and the planar grasp of those wedges is FC. The planar
// decision here is the exact condition that the six boundary-ray wrenches
// (f, (c - x_ref) x f / rho) of the three wedges positively span R^3, i.e.
// that no direction u has u . w >= 0 for all of them (Li's geometric
// condition says the same: an equilibrium exists with every force strictly
// inside its wedge). Only the pair normals w_a x w_b can be extreme rays of
// the dual cone in R^3, so 15 candidates decide it: O(1), no LP.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>

namespace inertigrasp::closure {

/// An open planar friction wedge {a right + b left : a, b > 0} at apex
/// `position`; `left` is counterclockwise of `right` by less than pi. Plane
/// coordinates relative to the torque reference point.
struct PlanarWedge {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};
  Eigen::Vector2d right{Eigen::Vector2d::UnitX()};
  Eigen::Vector2d left{Eigen::Vector2d::UnitY()};
};

struct PlanarClosure {
  bool force_closure = false;
  /// min over candidate directions u of min(max_k w_k.u, max_k -w_k.u) with
  /// unit u and unit-force wrenches: > 0 iff the wrenches positively span.
  double slack = 0.0;
};

/// Positive-span test of the six boundary wrenches of three planar wedges;
/// FC iff slack > tolerance. rho > 0 scales the torque.
[[nodiscard]] PlanarClosure planar_three_finger_closure(const std::array<PlanarWedge, 3>& wedges, double rho,
                                                        double tolerance);

/// Li's reduction of a circular Coulomb cone of half-angle alpha (tan alpha =
/// mu) to a plane whose unit normal p makes sin(beta) = |n . p| with the
/// cone axis n: the in-plane half-angle alpha' = acos(cos(alpha) / cos(beta)),
/// equivalently tan(alpha') = cos(beta) sqrt(mu^2 - tan^2 beta). Nothing when
/// sin(beta) >= sin(alpha): the cone meets the plane only at its apex.
[[nodiscard]] std::optional<double> in_plane_half_angle(double alpha, double sin_beta);

}  // namespace inertigrasp::closure
