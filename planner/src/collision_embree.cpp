// The alternative collision backend: parts against a mesh through Embree
// closest-point queries (RayScene::closest_point_within), a sphere at a time.
#include "collision_internal.hpp"

#include <algorithm>
#include <cmath>

namespace inertigrasp::planner::detail {

double squared_distance(const geometry::Box3& bounds, const Eigen::Vector3d& p) {
  const Eigen::Vector3d outside = (bounds.min - p).cwiseMax(p - bounds.max).cwiseMax(0.0);
  return outside.squaredNorm();
}

namespace {

// Can a ball of this radius about p reach the box? (Strictly farther: free.)
bool reaches(const geometry::Box3& bounds, const Eigen::Vector3d& p, double radius) {
  return squared_distance(bounds, p) <= radius * radius;
}

}  // namespace

bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds, const Sphere& sphere) {
  return reaches(bounds, sphere.center, sphere.radius) && scene.any_within(sphere.center, sphere.radius);
}

bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds, const Capsule& capsule,
                       double excess) {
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
    const Eigen::Vector3d center = capsule.a + t * (capsule.b - capsule.a);
    if (reaches(bounds, center, grown) && scene.any_within(center, grown)) return true;
  }
  return false;
}

namespace {

// Separating-axis test on the six face normals of the two boxes (the nine
// edge-edge axes are left out: this may miss a separation, never invent
// one), with the oriented box grown by `slack` along its axes.
bool separated(const geometry::Box3& bounds, const OrientedBox& box, double slack) {
  const Eigen::Matrix3d& R = box.X_OB.linear();
  const Eigen::Vector3d h = box.half_extents.array() + slack;
  const Eigen::Vector3d a = 0.5 * bounds.extent();
  const Eigen::Vector3d d = box.X_OB.translation() - bounds.center();
  const Eigen::Matrix3d absR = R.cwiseAbs();
  // Axes of the bounding box (object frame): the oriented box's projected radius is |R| h.
  if (((d.cwiseAbs() - a - absR * h).array() > 0.0).any()) return true;
  // Axes of the oriented box: the bounding box's projected radius is |R|^T a.
  return ((((R.transpose() * d).cwiseAbs() - h - absR.transpose() * a).array() > 0.0).any());
}

// Is the point p_O inside the box cell centred at c (box coordinates) with
// half-extents h?
bool inside_cell(const Eigen::Vector3d& p_B, const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  return ((p_B - c).cwiseAbs() - h).maxCoeff() <= 0.0;
}

// A hit is a surface point inside the cell, or within smallest_cell of a
// point of it (an undecided smallest cell): a cell that, grown by that much,
// misses the mesh's bounding box has none and needs no query.
bool cell_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds, const OrientedBox& box,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& h, double smallest_cell) {
  OrientedBox cell;
  cell.X_OB = box.X_OB * Eigen::Translation3d(c);
  cell.half_extents = h;
  if (separated(bounds, cell, smallest_cell)) return false;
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
  return cell_intersects(scene, bounds, box, c - shift, half, smallest_cell) ||
         cell_intersects(scene, bounds, box, c + shift, half, smallest_cell);
}

}  // namespace

bool embree_intersects(const geometry::RayScene& scene, const geometry::Box3& bounds, const OrientedBox& box,
                       double excess) {
  return cell_intersects(scene, bounds, box, Eigen::Vector3d::Zero(), box.half_extents,
                         excess * box.half_extents.minCoeff());
}

}  // namespace inertigrasp::planner::detail
