// The alternative collision backend: parts against a mesh through Embree
// closest-point queries (RayScene::closest_point_within), a sphere at a time.
#include "collision_internal.hpp"

#include <algorithm>
#include <cmath>

namespace inertigrasp::planner::detail {

bool embree_intersects(const geometry::RayScene& scene, const Sphere& sphere) {
  return scene.closest_point_within(sphere.center, sphere.radius).has_value();
}

bool embree_intersects(const geometry::RayScene& scene, const Capsule& capsule, double excess) {
  // Spheres of radius r' = (1 + excess) r centred every s along the axis
  // cover the capsule when (s / 2)^2 <= r'^2 - r^2: a point within r of its
  // foot q on the axis is within sqrt(r^2 + (s/2)^2) of the nearest centre.
  const double r = capsule.radius;
  const double grown = (1.0 + excess) * r;
  const double spacing = 2.0 * std::sqrt(grown * grown - r * r);
  const double length = (capsule.b - capsule.a).norm();
  const int intervals = std::max(1, static_cast<int>(std::ceil(length / spacing)));
  for (int i = 0; i <= intervals; ++i) {
    const double t = static_cast<double>(i) / intervals;
    if (scene.closest_point_within(capsule.a + t * (capsule.b - capsule.a), grown)) return true;
  }
  return false;
}

namespace {

// Is the point p_O inside the box cell centred at c (box coordinates) with
// half-extents h?
bool inside_cell(const Eigen::Vector3d& p_B, const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  return ((p_B - c).cwiseAbs() - h).maxCoeff() <= 0.0;
}

bool cell_intersects(const geometry::RayScene& scene, const OrientedBox& box, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& h, double smallest_cell) {
  const double radius = h.norm();  // the cell's circumscribed sphere
  const auto nearest = scene.closest_point_within(box.X_OB * c, radius);
  if (!nearest) return false;  // the circumscribed sphere is empty: so is the cell
  if (inside_cell(box.X_OB.inverse(Eigen::Isometry) * nearest->point, c, h)) return true;
  if (radius <= smallest_cell) return true;  // undecided within the tolerance: count it (conservative)
  // Split the longest side in two and look at both halves.
  int axis = 0;
  h.maxCoeff(&axis);
  Eigen::Vector3d half = h;
  half[axis] *= 0.5;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  shift[axis] = half[axis];
  return cell_intersects(scene, box, c - shift, half, smallest_cell) ||
         cell_intersects(scene, box, c + shift, half, smallest_cell);
}

}  // namespace

bool embree_intersects(const geometry::RayScene& scene, const OrientedBox& box, double excess) {
  return cell_intersects(scene, box, Eigen::Vector3d::Zero(), box.half_extents,
                         excess * box.half_extents.minCoeff());
}

}  // namespace inertigrasp::planner::detail
