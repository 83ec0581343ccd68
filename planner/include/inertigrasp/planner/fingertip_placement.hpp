// Where spherical fingertips touch the object: the seed paper's
// sub-algorithm 2 (contact points, its Fig. 2 and eqs. 4-6) and the same
// construction for the parallel-jaw and three-finger grippers, shared by all
// generators (generator.hpp). docs/algorithms.md section 8.
//
// The offset surface. A fingertip of radius R_f touches the object when its
// centre x is at distance exactly R_f from the surface: the level set
// dist(x, mesh) = R_f is the boundary of O (+) B(R_f), i.e. the offset facets
// (v + R_f n), the cylinders about the edges and the spheres about the
// vertices, with the overlaps of non-convex objects already resolved.
// OffsetSurface works on that level set through the object's BVH (Embree
// closest-point queries on RayScene: O(log F) per query, never O(F)):
// - first_touch_on_arc / first_touch_on_segment move a fingertip centre
//   along a circle or a segment and return the first position where it
//   touches. They march by conservative advancement (a step of
//   (dist - R_f) / speed cannot pass a contact: dist is 1-Lipschitz),
//   accelerated by Newton steps on dist - R_f that may run at most 0.5 R_f
//   of travel beyond the safe step (so they can skip only a region they clip
//   less than R_f / 32 deep), and close a bracketed root by regula falsi.
//   Facets, edge cylinders and vertex spheres (the gaps between offset
//   facets at convex edges) are handled alike, and a circle tangent to the
//   offset surface is a touch.
// - offset_facet_circle_points is the paper's closed form on one offset
//   facet (its eq. 4, as the quadratic of docs/algorithms.md section 8);
//   the placement snaps a touch whose contact lies inside a facet onto it,
//   so on facets P2' is the paper's point to rounding.
//
// Placement for the paper's gripper (two-finger-three-contact), from a frame
// (origin o, axes X, Y, Z):
// 1. Ray from o along X; P1 = the first point where it leaves the object
//    (the first hit whose outward normal has n.X > 0); P1' = P1 + R_f n.
//    Where another facet is closer than R_f to that point (a concave spot,
//    or the facet noise of a scanned surface, which made most candidates on
//    scanned meshes fail), P1' is pushed out along n to where it stops
//    penetrating (the first touch coming down the normal from P1 + 2 R_f n);
//    still penetrating at 2 R_f: "fingertip penetrates the object".
//    The grasp plane is the plane through P1' normal to Z (the paper's plane
//    through o would leave P1' off it whenever n.Z != 0).
// 2. P2' = the first touch of the circle c(psi) = P1' + R (cos psi X +
//    sin psi Y), psi from 0 (beyond P1, outside) to pi (back inside): the
//    second fingertip of the double finger swings about P1' until it touches;
//    psi in (0, pi) is the paper's +Y side (eq. 4).
// 3. Y = (P1' - P2') / R (eq. 5), X = Y x Z (eq. 6).
// 4. The thumb closes from outside: it starts at m + max_opening X (m the
//    midpoint of P1' P2') and moves towards m; P3' is its first touch (the
//    last exit of the offset surface within max_opening). A start already
//    inside the object or within R_f of it means the object is too wide.
// 5. The grasp origin is the midpoint of P3' and m; X_OG = [X Y Z | origin].
// Contacts: the closest surface point p to each centre x, inward normal
// (p - x) / |p - x|. A centre closer than R_f (1 - tol) to the surface is
// rejected (overlapping offset facets of non-convex objects), as is an
// opening (|P3' - m|) below min_opening.
// Parallel jaw: steps 1 and 4 with m = P1' and X = -X_frame (the second jaw
// closes from outside towards the first); Y = -Y_frame keeps the frame
// right-handed. Three finger: three fingertips close from distance
// max_opening / 2 towards o along X rotated by 0, 120 and 240 degrees about
// Z (Borst's rays), each stopping at its first touch; the opening (the
// diameter of the circle through the three centres, gripper.hpp) must lie
// in [min_opening, max_opening].
//
// All positions in the object frame, metres. Thread safe (const queries on
// the shared RayScene).
#pragma once

#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/grasp.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace inertigrasp::planner {

enum class TouchStatus {
  Touch,         ///< found: |dist - R_f| <= tolerance at `center`
  StartsInside,  ///< the start of the path is already closer than R_f - tolerance
  NoTouch,       ///< the path ends without touching
  NotConverged,  ///< a grazing approach did not converge within the iteration limit
};

struct Touch {
  TouchStatus status = TouchStatus::NoTouch;
  double parameter = 0.0;             ///< arc angle (radians) or segment length (metres) from the start
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};  ///< the fingertip centre at the touch
  geometry::ClosestPoint closest{};   ///< its closest surface point (the contact)
};

class OffsetSurface {
 public:
  /// `relative_tolerance` times `fingertip_radius` is the touch tolerance.
  /// Throws InputError unless the radius is finite and > 0 and the relative
  /// tolerance in (0, 1e-3].
  OffsetSurface(const geometry::RayScene& scene, double fingertip_radius, double relative_tolerance = 1e-9);

  [[nodiscard]] double radius() const { return radius_; }
  /// Absolute touch tolerance (metres).
  [[nodiscard]] double tolerance() const { return tolerance_; }
  [[nodiscard]] const geometry::RayScene& scene() const { return *scene_; }

  /// dist(x, surface) - R_f (negative: a fingertip at x penetrates).
  [[nodiscard]] double excess(const Eigen::Vector3d& x) const;

  /// Moves a centre from `from` to `to` and returns its first touch.
  /// `hint`: a triangle likely near the path's start (seeds the first
  /// closest-point query; the answer does not depend on it).
  [[nodiscard]] Touch first_touch_on_segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                             std::optional<std::uint32_t> hint = std::nullopt) const;

  /// Moves a centre along c(psi) = center + radius (cos psi u + sin psi v),
  /// psi from 0 to max_angle (u, v orthonormal), and returns its first touch.
  /// `hint` as for first_touch_on_segment.
  [[nodiscard]] Touch first_touch_on_arc(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                         const Eigen::Vector3d& v, double radius, double max_angle,
                                         std::optional<std::uint32_t> hint = std::nullopt) const;

 private:
  template <class Curve>
  Touch march(const Curve& curve, double speed, double length, std::optional<std::uint32_t> hint) const;

  const geometry::RayScene* scene_;
  double radius_;
  double tolerance_;
};

/// The paper's eq. 4 on one facet: the points x of the offset facet
/// (a, b, c) + R_f n (n the unit normal of the counter-clockwise triangle)
/// that lie in the plane through `plane_point` with normal `plane_normal`
/// and at distance `radius` from `circle_center` (a point of that plane).
/// The plane cuts the offset facet in a segment [A, B]; the points solve
/// (d.d) t^2 + 2 (f.d) t + (f.f - radius^2) = 0, d = B - A, f = A - center,
/// t in [0, 1]. Zero, one (tangent) or two points; none for a facet parallel
/// to the plane or without area.
[[nodiscard]] std::vector<Eigen::Vector3d> offset_facet_circle_points(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double fingertip_radius,
    const Eigen::Vector3d& plane_point, const Eigen::Vector3d& plane_normal, const Eigen::Vector3d& circle_center,
    double radius);

/// A frame to place fingertips from: origin and axes (columns X, Y, Z,
/// orthonormal, right-handed), object frame.
struct PlacementFrame {
  Eigen::Vector3d origin{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d axes{Eigen::Matrix3d::Identity()};
};

/// Sub-algorithm 2 (or its parallel-jaw / three-finger variant, by the
/// setup's gripper kind) from `frame`; `origin` is copied into the grasp.
[[nodiscard]] Candidate place_fingertips(const GenerationSetup& setup, const PlacementFrame& frame,
                                         const GraspOrigin& origin);

}  // namespace inertigrasp::planner
