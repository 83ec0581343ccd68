// Primitive wrenches of a grasp (docs/algorithms.md, sections 3-4):
//   w_ij = (f_ij, (p_i - x_ref) x f_ij / rho)  in R^6,
// one per friction-cone edge f_ij of every contact, x_ref the object's centre
// of mass. A soft finger adds the torsional moment +-torsional_mu n / rho to
// each edge (2 m primitives); a frictionless contact (or mu = 0) gives one.
// The columns of `wrenches` span the grasp wrench space W1 = conv{w_ij}.
#pragma once

#include <inertigrasp/wrench/contact.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <Eigen/Core>

#include <span>
#include <vector>

namespace inertigrasp::wrench {

using Wrench = Eigen::Matrix<double, 6, 1>;
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The conventions a wrench set (and every metric computed on it) used.
struct WrenchConventions {
  ConeOptions cone;
  TorqueScale rho;
  Eigen::Vector3d reference_point{Eigen::Vector3d::Zero()};  ///< torque origin: the CM
};

struct WrenchSet {
  WrenchMatrix wrenches;           ///< 6 x K primitive wrenches
  std::vector<int> contact_index;  ///< K entries: the contact each column came from
  WrenchConventions conventions;
};

/// Builds the primitive wrenches. Throws InputError for an unusable contact
/// (see contacts_problem(); callers that must not throw check it first), for
/// invalid cone options or rho.
[[nodiscard]] WrenchSet primitive_wrenches(std::span<const Contact> contacts,
                                           const WrenchConventions& conventions);

/// Numerical rank of a 6 x K wrench matrix (singular values above
/// tolerance * the largest one).
[[nodiscard]] int wrench_rank(const WrenchMatrix& wrenches, double relative_tolerance = 1e-9);

}  // namespace inertigrasp::wrench
