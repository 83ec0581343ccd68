#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>

namespace inertigrasp::wrench {

const char* to_string(ConeApproximation approximation) {
  return approximation == ConeApproximation::Inscribed ? "inscribed" : "circumscribed";
}

void validate(const ConeOptions& options) {
  if (options.edges < 3 || options.edges > 4096)
    throw InputError("friction cone edges m = " + std::to_string(options.edges) +
                     " (accepted: 3 <= m <= 4096)");
}

TangentFrame tangent_frame(const Eigen::Vector3d& n) {
  // z x n vanishes when n is (anti)parallel to z; the convention then uses x.
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitZ().cross(n);
  if (t1.norm() < 1e-9) t1 = Eigen::Vector3d::UnitX().cross(n);
  t1.normalize();
  return {t1, n.cross(t1)};
}

Eigen::Matrix3Xd friction_cone_edges(const Contact& contact, const ConeOptions& options) {
  if (auto problem = contact_problem(contact)) throw InputError("friction cone: " + *problem);
  validate(options);
  const Eigen::Vector3d n = contact.normal.normalized();
  if (contact.model == ContactModel::Frictionless || contact.mu == 0.0) return n;

  const int m = options.edges;
  // The circumscribed polygon's edge midpoints touch the true cone.
  const double mu = options.approximation == ConeApproximation::Inscribed
                        ? contact.mu
                        : contact.mu / std::cos(std::numbers::pi / m);
  const TangentFrame frame = tangent_frame(n);
  Eigen::Matrix3Xd edges(3, m);
  for (int j = 0; j < m; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / m;
    edges.col(j) = n + mu * (std::cos(theta) * frame.t1 + std::sin(theta) * frame.t2);
  }
  return edges;
}

}  // namespace inertigrasp::wrench
