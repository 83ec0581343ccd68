#include "grasp_matrix_spectrum.hpp"

#include "metric_support.hpp"

#include <inertigrasp/wrench/grasp_matrix.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace inertigrasp::quality::detail {

std::optional<Eigen::Matrix<double, 6, 1>> grasp_matrix_singular_values(std::span<const wrench::Contact> contacts,
                                                                        const QualityOptions& options,
                                                                        QualityResult& result) {
  if (!contacts_usable(contacts, result)) return std::nullopt;
  const auto G =
      wrench::grasp_matrix(contacts, options.conventions.reference_point, options.conventions.rho.value);
  // G G^T is 6 x 6 whatever the number of contacts: its eigenvalues are the
  // squared singular values, cheaper than an SVD of the 6 x 3n matrix.
  const Eigen::Matrix<double, 6, 6> GGt = G * G.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(GGt, Eigen::EigenvaluesOnly);
  Eigen::Matrix<double, 6, 1> sigma;
  for (int i = 0; i < 6; ++i) sigma(i) = std::sqrt(std::max(0.0, eigen.eigenvalues()(5 - i)));
  int rank = 0;
  for (int i = 0; i < 6; ++i)
    if (sigma(i) > 1e-9 * sigma(0)) ++rank;
  if (!(sigma(0) > 0.0)) rank = 0;
  if (rank < 6) {
    set_status(result, QualityStatus::DegenerateInput,
               "grasp matrix has rank " + std::to_string(rank) + " < 6: some wrench cannot be resisted");
    return std::nullopt;
  }
  return sigma;
}

QualityCapabilities grasp_matrix_capabilities(std::string_view summary) {
  QualityCapabilities caps;
  caps.min_contacts = 1;
  caps.uses_wrench_conventions = true;  // reference point and rho; the cone does not enter
  caps.summary = summary;
  return caps;
}

}  // namespace inertigrasp::quality::detail
