// The grasp matrix G (Roa & Suarez 2015; docs/algorithms.md, section 7): the map
// from contact-force coordinates to the object wrench about the CM. A hard
// finger contributes the 6 x 3 block [E; [p_i - x_ref]x / rho], a
// frictionless contact the column [n; (p_i - x_ref) x n / rho], a soft
// finger the hard block plus the column [0; n / rho].
#pragma once

#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Core>

#include <span>

namespace inertigrasp::wrench {

/// 6 x (sum of contact dimensions) grasp matrix. rho = 1 gives the plain
/// geometric matrix. Throws InputError for unusable contacts or rho <= 0.
[[nodiscard]] Eigen::Matrix<double, 6, Eigen::Dynamic> grasp_matrix(std::span<const Contact> contacts,
                                                                    const Eigen::Vector3d& reference_point,
                                                                    double rho = 1.0);

/// The 3 x 3 matrix [v]x with [v]x u = v x u.
[[nodiscard]] Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v);

}  // namespace inertigrasp::wrench
