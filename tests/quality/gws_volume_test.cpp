// gws-volume: the 6-D volume of W1 = conv{w_ij}. Closed form: six antipodal
// pairs of frictionless contacts give wrenches +-a_k, whose hull is the
// cross-polytope A conv{+-e_k} of volume 2^6 / 6! |det A|; plus the documented
// rho^-3 scaling and invariance to rotating the grasp about the CM's z axis.
#include "quality_test_objects.hpp"

#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <random>

namespace inertigrasp::quality {
namespace {

QualityOptions with_rho(double rho) {
  QualityOptions options;
  options.conventions.rho = wrench::given_torque_scale(rho);
  return options;
}

TEST(GwsVolume, CrossPolytopeOfAntipodalFrictionlessPairs) {
  std::mt19937 rng(23);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<wrench::Contact> contacts;
    Eigen::Matrix<double, 6, 6> A;
    const double rho = 0.5 + trial;
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
      const Eigen::Vector3d n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      contacts.push_back({p, n, 0.0, wrench::ContactModel::Frictionless, 0.0});
      contacts.push_back({p + 1.5 * n, -n, 0.0, wrench::ContactModel::Frictionless, 0.0});  // wrench -a_k
      A.col(k) << n, p.cross(n) / rho;
    }
    const double expected = 64.0 / 720.0 * std::abs(A.determinant());
    const QualityResult r = evaluate_quality("gws-volume", contacts, with_rho(rho));
    ASSERT_EQ(r.status, QualityStatus::Decided) << r.reason;
    EXPECT_NEAR(r.value, expected, 1e-10 * expected) << "trial " << trial;
  }
}

TEST(GwsVolume, ScalesAsRhoToTheMinusThreeAndIgnoresRotations) {
  const auto contacts = test::equator_grasp();
  const double v1 = evaluate_quality("gws-volume", contacts, with_rho(1.0)).value;
  ASSERT_GT(v1, 0.0);
  EXPECT_NEAR(evaluate_quality("gws-volume", contacts, with_rho(2.0)).value, v1 / 8.0, 1e-9 * v1);
  // About z only: the pinned cone frame t1 = z x n turns with such rotations
  // (for others the cone polygon itself changes and so does the volume).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(evaluate_quality("gws-volume", test::rotated(contacts, R), with_rho(1.0)).value, v1, 1e-9 * v1);
}

TEST(GwsVolume, GrowsWithFriction) {
  // W1(mu) is inside W1(mu') for mu < mu' (the cone edges move out radially).
  double previous = 0.0;
  for (double mu : {0.1, 0.3, 0.5, 0.8}) {
    const double v = evaluate_quality("gws-volume", test::equator_grasp(1.0, mu), with_rho(1.0)).value;
    EXPECT_GT(v, previous) << mu;
    previous = v;
  }
}

}  // namespace
}  // namespace inertigrasp::quality
