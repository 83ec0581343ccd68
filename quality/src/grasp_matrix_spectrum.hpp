// Singular values of the grasp matrix G (docs/algorithms.md section 7), shared by
// the three algebraic measures gm-min-singular-value, gm-ellipsoid-volume and
// gm-isotropy. Internal.
#pragma once

#include <inertigrasp/quality/quality_metric.hpp>

#include <Eigen/Core>

#include <optional>
#include <span>

namespace inertigrasp::quality::detail {

/// The six singular values of G (descending), with G built about the options'
/// reference point and scaled by its rho (w = (f, tau / rho), as the wrench
/// metrics). Nothing, with DegenerateInput set, for unusable contacts or
/// rank G < 6 (a singular value below 1e-9 times the largest).
std::optional<Eigen::Matrix<double, 6, 1>> grasp_matrix_singular_values(std::span<const wrench::Contact> contacts,
                                                                        const QualityOptions& options,
                                                                        QualityResult& result);

/// Capabilities of the three measures (any contact count from 1; G needs
/// at least 2 hard contacts for rank 6, which is reported as a status).
QualityCapabilities grasp_matrix_capabilities(std::string_view summary);

}  // namespace inertigrasp::quality::detail
