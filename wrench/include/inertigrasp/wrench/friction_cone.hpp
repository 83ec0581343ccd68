// Linearised Coulomb friction cones (docs/conventions.md, "Contacts and
// friction"; docs/algorithms.md section 4): the pinned convention shared with
// GraspIt! and Dex-Net so that values compare,
//   f_j = n + mu (cos th_j t1 + sin th_j t2),  th_j = 2 pi j / m,
// with a UNIT NORMAL component (|f_j| = sqrt(1 + mu^2)), the first edge along
// t1 = normalize(z x n) (x x n when n is parallel to z) and t2 = n x t1.
// The inscribed polygon (default) lies inside the true cone; the
// circumscribed one (mu / cos(pi/m)) contains it, so metrics are bracketed.
#pragma once

#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Core>

namespace inertigrasp::wrench {

enum class ConeApproximation { Inscribed, Circumscribed };

struct ConeOptions {
  int edges = 8;  ///< m >= 3
  ConeApproximation approximation = ConeApproximation::Inscribed;
  friend bool operator==(const ConeOptions&, const ConeOptions&) = default;
};

[[nodiscard]] const char* to_string(ConeApproximation approximation);

/// Throws InputError unless edges >= 3 (and at most 4096).
void validate(const ConeOptions& options);

/// The tangent pair (t1, t2) of the pinned convention for a unit normal n.
struct TangentFrame {
  Eigen::Vector3d t1, t2;
};
[[nodiscard]] TangentFrame tangent_frame(const Eigen::Vector3d& unit_normal);

/// Edge forces of the contact's cone as the columns of a 3 x m matrix (3 x 1:
/// the normal itself, for a frictionless contact or mu = 0). The contact must
/// be usable (contact_problem() empty); throws InputError otherwise.
[[nodiscard]] Eigen::Matrix3Xd friction_cone_edges(const Contact& contact, const ConeOptions& options);

}  // namespace inertigrasp::wrench
