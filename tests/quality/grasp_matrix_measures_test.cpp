// gm-min-singular-value, gm-ellipsoid-volume, gm-isotropy (Roa & Suarez 2015;
// docs/algorithms.md section 7): the equator closed form G G^T = diag(3,3,3,1.5,1.5,3),
// an independent SVD of wrench::grasp_matrix on random grasps, invariance to
// rotating the grasp about the CM, and rank deficiency as a status.
#include "quality_test_objects.hpp"

#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <random>

namespace inertigrasp::quality {
namespace {

QualityOptions options_with_rho(double rho, Eigen::Vector3d cm = Eigen::Vector3d::Zero()) {
  QualityOptions options;
  options.conventions.rho = wrench::given_torque_scale(rho);
  options.conventions.reference_point = cm;
  return options;
}

double value(std::string_view id, const std::vector<wrench::Contact>& contacts, const QualityOptions& options) {
  const QualityResult r = evaluate_quality(id, contacts, options);
  EXPECT_EQ(r.status, QualityStatus::Decided) << id << ": " << r.reason;
  return r.value;
}

TEST(GraspMatrixMeasures, EquatorGraspClosedForms) {
  const auto contacts = test::equator_grasp();
  const QualityOptions options = options_with_rho(1.0);
  EXPECT_NEAR(value("gm-min-singular-value", contacts, options), std::sqrt(1.5), 1e-12);
  EXPECT_NEAR(value("gm-isotropy", contacts, options), std::sqrt(1.5 / 3.0), 1e-12);
  EXPECT_NEAR(value("gm-ellipsoid-volume", contacts, options), 13.5, 1e-11);
}

TEST(GraspMatrixMeasures, AgreeWithAnIndependentSvd) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 50; ++trial) {
    const auto contacts = test::random_sphere_grasp(rng, 2 + trial % 6);
    const Eigen::Vector3d cm(0.1, -0.2, 0.05);
    const double rho = 0.5 + 0.1 * (trial % 7);
    const auto G = wrench::grasp_matrix(contacts, cm, rho);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(G);
    const Eigen::VectorXd s = svd.singularValues();
    if (s(5) <= 1e-6 * s(0)) continue;
    const QualityOptions options = options_with_rho(rho, cm);
    EXPECT_NEAR(value("gm-min-singular-value", contacts, options), s(5), 1e-10 * s(0));
    EXPECT_NEAR(value("gm-isotropy", contacts, options), s(5) / s(0), 1e-10);
    EXPECT_NEAR(value("gm-ellipsoid-volume", contacts, options), s.head<6>().prod(), 1e-9 * s.head<6>().prod());
  }
}

TEST(GraspMatrixMeasures, InvariantToRotatingTheGraspAboutTheCm) {
  std::mt19937 rng(4);
  const auto contacts = test::random_sphere_grasp(rng, 4);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto turned = test::rotated(contacts, R);
  for (const char* id : {"gm-min-singular-value", "gm-isotropy", "gm-ellipsoid-volume"}) {
    const double a = value(id, contacts, options_with_rho(1.0)), b = value(id, turned, options_with_rho(1.0));
    EXPECT_NEAR(a, b, 1e-10 * std::max(1.0, a)) << id;
  }
}

TEST(GraspMatrixMeasures, TorqueScaleEntersAsDocumented) {
  // Equator grasp: the torque block of G G^T scales by 1 / rho^2.
  const auto contacts = test::equator_grasp();
  EXPECT_NEAR(value("gm-ellipsoid-volume", contacts, options_with_rho(2.0)), 13.5 / 8.0, 1e-11);
  EXPECT_NEAR(value("gm-min-singular-value", contacts, options_with_rho(2.0)), std::sqrt(1.5) / 2.0, 1e-12);
}

TEST(GraspMatrixMeasures, RankDeficientGraspMatrixIsDegenerate) {
  // Two hard contacts cannot resist a moment about their line: rank 5.
  for (const char* id : {"gm-min-singular-value", "gm-isotropy", "gm-ellipsoid-volume"}) {
    const QualityResult r = evaluate_quality(id, test::antipodal_pair(), options_with_rho(1.0));
    EXPECT_EQ(r.status, QualityStatus::DegenerateInput) << id;
    EXPECT_NE(r.reason.find("rank 5"), std::string::npos) << r.reason;
    EXPECT_EQ(r.value, 0.0);
  }
}

}  // namespace
}  // namespace inertigrasp::quality
