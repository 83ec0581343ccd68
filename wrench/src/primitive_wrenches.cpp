#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>

namespace inertigrasp::wrench {

WrenchSet primitive_wrenches(std::span<const Contact> contacts, const WrenchConventions& conventions) {
  if (auto problem = contacts_problem(contacts)) throw InputError("primitive wrenches: " + *problem);
  validate(conventions.cone);
  const double rho = given_torque_scale(conventions.rho.value).value;  // validates
  if (!conventions.reference_point.allFinite())
    throw InputError("primitive wrenches: the reference point (centre of mass) is not finite");

  std::vector<Eigen::Matrix3Xd> edges;
  edges.reserve(contacts.size());
  Eigen::Index columns = 0;
  for (const Contact& c : contacts) {
    edges.push_back(friction_cone_edges(c, conventions.cone));
    const bool torsional = c.model == ContactModel::SoftFinger && c.torsional_mu > 0.0;
    columns += edges.back().cols() * (torsional ? 2 : 1);
  }

  WrenchSet set;
  set.conventions = conventions;
  set.wrenches.resize(6, columns);
  set.contact_index.reserve(static_cast<std::size_t>(columns));
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    const Eigen::Vector3d r = c.position - conventions.reference_point;
    const bool torsional = c.model == ContactModel::SoftFinger && c.torsional_mu > 0.0;
    const Eigen::Vector3d spin = torsional ? Eigen::Vector3d(c.torsional_mu * c.normal.normalized())
                                           : Eigen::Vector3d::Zero();
    for (Eigen::Index j = 0; j < edges[i].cols(); ++j) {
      const Eigen::Vector3d f = edges[i].col(j);
      const Eigen::Vector3d tau = r.cross(f);
      for (int sign : {+1, -1}) {
        if (sign < 0 && !torsional) break;
        set.wrenches.col(k).head<3>() = f;
        set.wrenches.col(k).tail<3>() = (tau + sign * spin) / rho;
        set.contact_index.push_back(static_cast<int>(i));
        ++k;
      }
    }
  }
  return set;
}

int wrench_rank(const WrenchMatrix& wrenches, double relative_tolerance) {
  if (wrenches.cols() == 0) return 0;
  const Eigen::JacobiSVD<WrenchMatrix> svd(wrenches);
  const auto& s = svd.singularValues();
  if (!(s(0) > 0.0)) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > relative_tolerance * s(0)) ++rank;
  return rank;
}

}  // namespace inertigrasp::wrench
