#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <Eigen/Geometry>

namespace inertigrasp::wrench {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> grasp_matrix(std::span<const Contact> contacts,
                                                      const Eigen::Vector3d& reference_point, double rho) {
  if (auto problem = contacts_problem(contacts)) throw InputError("grasp matrix: " + *problem);
  rho = given_torque_scale(rho).value;
  Eigen::Index columns = 0;
  for (const Contact& c : contacts)
    columns += c.model == ContactModel::Frictionless ? 1 : (c.model == ContactModel::HardFinger ? 3 : 4);

  Eigen::Matrix<double, 6, Eigen::Dynamic> G = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, columns);
  Eigen::Index k = 0;
  for (const Contact& c : contacts) {
    const Eigen::Vector3d r = c.position - reference_point;
    const Eigen::Vector3d n = c.normal.normalized();
    if (c.model == ContactModel::Frictionless) {
      G.col(k).head<3>() = n;
      G.col(k).tail<3>() = r.cross(n) / rho;
      k += 1;
      continue;
    }
    G.block<3, 3>(0, k) = Eigen::Matrix3d::Identity();
    G.block<3, 3>(3, k) = cross_matrix(r) / rho;
    k += 3;
    if (c.model == ContactModel::SoftFinger) {
      G.col(k).tail<3>() = n / rho;
      k += 1;
    }
  }
  return G;
}

}  // namespace inertigrasp::wrench
