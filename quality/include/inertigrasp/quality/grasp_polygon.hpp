// The grasp polygon: the polygon whose corners are the contact points (Roa &
// Suarez 2015, "contact geometry" measures; docs/algorithms.md section 7), behind
// the metrics grasp-polygon-area (higher is better) and grasp-polygon-shape
// (lower is better).
//
// Three contacts span a triangle. For n > 3 contacts, which in general are not
// coplanar, the points are projected on their least-squares plane (normal =
// the eigenvector of the smallest eigenvalue of their scatter matrix) and
// joined in the order of their angle about the centroid, which gives a simple
// star-shaped polygon; `planarity` reports how far the contacts were from that
// plane so a caller can tell a real polygon from a projection.
//
// Shape (Kim et al., as reviewed by Roa & Suarez):
//   Q = (1 / theta_max) sum_i |theta_i - theta_bar|,  theta_bar = 180 (n - 2) / n,
//   theta_max = (n - 2)(180 - theta_bar) + 2 theta_bar,
// theta_i the interior angles in degrees; theta_max is the sum for the most
// degenerate polygon (two angles 0, the others 180), so Q is in [0, 1] for a
// convex polygon and 0 for a regular one.
#pragma once

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace inertigrasp::quality {

struct GraspPolygon {
  bool valid = false;   ///< false: < 3 points, coincident or collinear points (spread ratio < 1e-6; see reason)
  std::string reason;
  std::vector<int> order;                      ///< point indices, counter-clockwise about the plane normal
  std::vector<double> interior_angles_degrees; ///< at order[k], in (0, 360)
  double area = 0.0;                           ///< of the projected polygon (length^2)
  double planarity = 0.0;                      ///< largest distance of a point from the fitted plane (length)
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
};

/// The grasp polygon of finite points (non-finite ones give valid = false).
[[nodiscard]] GraspPolygon grasp_polygon(std::span<const Eigen::Vector3d> points);

/// Roa & Suarez's shape measure of a valid polygon (formula above).
[[nodiscard]] double grasp_polygon_shape(const GraspPolygon& polygon);

}  // namespace inertigrasp::quality
