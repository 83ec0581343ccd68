#include "canonical_grasps.hpp"

#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace inertigrasp::wrench {
namespace {

TEST(PrimitiveWrenches, TorqueIsMomentAboutReferenceOverRho) {
  const std::vector<Contact> contacts = test::equator_grasp(2.0);
  WrenchConventions conv;
  conv.reference_point = {0.5, -1.0, 3.0};
  conv.rho = given_torque_scale(4.0);
  const WrenchSet set = primitive_wrenches(contacts, conv);
  ASSERT_EQ(set.wrenches.cols(), 24);
  const Eigen::Matrix3Xd edges = friction_cone_edges(contacts[1], conv.cone);
  for (int j = 0; j < 8; ++j) {
    const auto w = set.wrenches.col(8 + j);
    EXPECT_EQ(set.contact_index[8 + static_cast<std::size_t>(j)], 1);
    EXPECT_TRUE(w.head<3>().isApprox(edges.col(j)));
    const Eigen::Vector3d tau = (contacts[1].position - conv.reference_point).cross(edges.col(j)) / 4.0;
    EXPECT_TRUE(w.tail<3>().isApprox(tau, 1e-14));
  }
}

TEST(PrimitiveWrenches, SoftFingerAddsBothTorsionalSigns) {
  std::vector<Contact> contacts = test::antipodal_pair();
  for (auto& c : contacts) {
    c.model = ContactModel::SoftFinger;
    c.torsional_mu = 0.1;
  }
  const WrenchSet set = primitive_wrenches(contacts, {});
  ASSERT_EQ(set.wrenches.cols(), 32);
  // Contact 0 at +x pushing along -x: its spins are +-0.1 (-x).
  EXPECT_NEAR((set.wrenches.col(0) - set.wrenches.col(1)).tail<3>().x(), -0.2, 1e-15);
  // Two soft fingers span all six directions; two hard ones only five.
  EXPECT_EQ(wrench_rank(set.wrenches), 6);
  EXPECT_EQ(wrench_rank(primitive_wrenches(test::antipodal_pair(), {}).wrenches), 5);
}

TEST(PrimitiveWrenches, RejectsUnusableContactsAndRho) {
  std::vector<Contact> contacts = test::equator_grasp();
  contacts[2].normal = Eigen::Vector3d::Zero();
  EXPECT_THROW((void)primitive_wrenches(contacts, {}), InputError);
  WrenchConventions conv;
  conv.rho.value = 0.0;
  EXPECT_THROW((void)primitive_wrenches(test::equator_grasp(), conv), InputError);
}

TEST(GraspMatrix, EquatorGraspClosedForms) {
  // docs/algorithms.md section 4: G G^T = diag(3,3,3,1.5,1.5,3), sigma_min = 1.224745,
  // isotropy 0.707107, sqrt(det G G^T) = 13.5.
  const auto G = grasp_matrix(test::equator_grasp(), Eigen::Vector3d::Zero());
  ASSERT_EQ(G.cols(), 9);
  Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
  expected.diagonal() << 3, 3, 3, 1.5, 1.5, 3;
  EXPECT_TRUE((G * G.transpose()).isApprox(expected, 1e-14));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(G);
  const auto s = svd.singularValues();
  EXPECT_NEAR(s(5), 1.224745, 1e-6);
  EXPECT_NEAR(s(5) / s(0), 0.707107, 1e-6);
  EXPECT_NEAR(std::sqrt((G * G.transpose()).determinant()), 13.5, 1e-12);
}

TEST(GraspMatrix, CrossMatrixIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_TRUE((cross_matrix(a) * b).isApprox(a.cross(b)));
}

}  // namespace
}  // namespace inertigrasp::wrench
