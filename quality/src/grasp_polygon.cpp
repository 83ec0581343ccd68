#include <inertigrasp/quality/grasp_polygon.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace inertigrasp::quality {

GraspPolygon grasp_polygon(std::span<const Eigen::Vector3d> points) {
  GraspPolygon polygon;
  const std::size_t n = points.size();
  if (n < 3) {
    polygon.reason = std::to_string(n) + " points: a polygon needs at least 3";
    return polygon;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) {
      polygon.reason = "a contact position is not finite";
      return polygon;
    }
    centroid += p;
  }
  centroid /= static_cast<double>(n);

  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  // Collinear (or coincident) points have a one-dimensional scatter. The
  // eigenvalues carry round-off of about 1e-16 lambda_max, so the test is on
  // their ratio: a spread ratio below 1e-6 (e.g. a triangle a million times
  // longer than high) counts as collinear.
  if (!(lambda(2) > 0.0) || lambda(1) <= 1e-12 * lambda(2)) {
    polygon.reason = "the contacts are collinear or coincident";
    return polygon;
  }
  const Eigen::Vector3d u = eigen.eigenvectors().col(2), v = eigen.eigenvectors().col(1);
  polygon.normal = u.cross(v);

  std::vector<Eigen::Vector2d> flat(n);
  std::vector<double> angle(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points[i] - centroid;
    flat[i] = {d.dot(u), d.dot(v)};
    angle[i] = std::atan2(flat[i].y(), flat[i].x());
    polygon.planarity = std::max(polygon.planarity, std::abs(d.dot(polygon.normal)));
  }
  polygon.order.resize(n);
  std::iota(polygon.order.begin(), polygon.order.end(), 0);
  std::sort(polygon.order.begin(), polygon.order.end(),
            [&](int a, int b) { return angle[static_cast<std::size_t>(a)] < angle[static_cast<std::size_t>(b)]; });

  const double scale = std::sqrt(lambda(2));
  double twice_area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& prev = flat[static_cast<std::size_t>(polygon.order[(k + n - 1) % n])];
    const Eigen::Vector2d& here = flat[static_cast<std::size_t>(polygon.order[k])];
    const Eigen::Vector2d& next = flat[static_cast<std::size_t>(polygon.order[(k + 1) % n])];
    const Eigen::Vector2d to_prev = prev - here, to_next = next - here;
    if (to_prev.norm() <= 1e-12 * scale || to_next.norm() <= 1e-12 * scale) {
      polygon.reason = "two contacts coincide";
      polygon.interior_angles_degrees.clear();
      return polygon;
    }
    // Counter-clockwise polygon: the interior angle turns from the next edge
    // to the previous one counter-clockwise.
    double a = std::atan2(to_next.x() * to_prev.y() - to_next.y() * to_prev.x(), to_next.dot(to_prev));
    if (a < 0.0) a += 2.0 * std::numbers::pi;
    polygon.interior_angles_degrees.push_back(a * 180.0 / std::numbers::pi);
    twice_area += here.x() * next.y() - next.x() * here.y();
  }
  polygon.area = 0.5 * std::abs(twice_area);
  polygon.valid = true;
  return polygon;
}

double grasp_polygon_shape(const GraspPolygon& polygon) {
  const double n = static_cast<double>(polygon.interior_angles_degrees.size());
  if (!polygon.valid || n < 3) return std::nan("");
  const double mean = 180.0 * (n - 2.0) / n;
  const double worst = (n - 2.0) * (180.0 - mean) + 2.0 * mean;
  double sum = 0.0;
  for (double theta : polygon.interior_angles_degrees) sum += std::abs(theta - mean);
  return sum / worst;
}

}  // namespace inertigrasp::quality
