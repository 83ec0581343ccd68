#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace inertigrasp::wrench {
namespace {

TEST(FrictionCone, PinnedConventionFirstEdgeAlongZCrossN) {
  const Contact c{{0, 0, 0}, {-1, 0, 0}, 0.5, ContactModel::HardFinger, 0.0};
  const Eigen::Matrix3Xd edges = friction_cone_edges(c, {});
  ASSERT_EQ(edges.cols(), 8);
  // t1 = normalize(z x n) = normalize((0,0,1) x (-1,0,0)) = (0,-1,0).
  EXPECT_TRUE(edges.col(0).isApprox(Eigen::Vector3d(-1, -0.5, 0), 1e-15));
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(edges.col(j).dot(Eigen::Vector3d(-1, 0, 0)), 1.0, 1e-15);  // unit normal component
    EXPECT_NEAR(edges.col(j).norm(), std::sqrt(1.25), 1e-15);
  }
}

TEST(FrictionCone, NormalAlongZUsesXCrossN) {
  const TangentFrame f = tangent_frame({0, 0, 1});
  EXPECT_TRUE(f.t1.isApprox(Eigen::Vector3d(0, -1, 0)));  // x x z = -y
  EXPECT_TRUE(f.t2.isApprox(Eigen::Vector3d(1, 0, 0)));   // z x (-y) = x
}

TEST(FrictionCone, CircumscribedEdgeMidpointsTouchTheTrueCone) {
  const Contact c{{0, 0, 0}, {0.3, -0.2, 0.9}, 0.7, ContactModel::HardFinger, 0.0};
  for (int m : {3, 4, 8, 16}) {
    const Eigen::Matrix3Xd e = friction_cone_edges(c, {m, ConeApproximation::Circumscribed});
    const Eigen::Vector3d n = c.normal.normalized();
    const Eigen::Vector3d mid = 0.5 * (e.col(0) + e.col(1));
    const double tangential = (mid - mid.dot(n) * n).norm();
    EXPECT_NEAR(tangential / mid.dot(n), 0.7, 1e-12) << "m = " << m;
  }
}

TEST(FrictionCone, FrictionlessAndZeroMuGiveTheNormalOnly) {
  Contact c{{0, 0, 0}, {0, 0, 2}, 0.0, ContactModel::HardFinger, 0.0};
  EXPECT_EQ(friction_cone_edges(c, {}).cols(), 1);
  c.mu = 0.4;
  c.model = ContactModel::Frictionless;
  const Eigen::Matrix3Xd e = friction_cone_edges(c, {});
  ASSERT_EQ(e.cols(), 1);
  EXPECT_TRUE(e.col(0).isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(FrictionCone, BadInputThrowsWithReason) {
  Contact c;
  EXPECT_THROW((void)friction_cone_edges(c, {2, ConeApproximation::Inscribed}), InputError);
  c.normal = Eigen::Vector3d::Zero();
  EXPECT_THROW((void)friction_cone_edges(c, {}), InputError);
  c.normal = {0, 0, std::nan("")};
  EXPECT_EQ(*contact_problem(c), "normal is not finite");
  c.normal = {0, 0, 1};
  c.mu = -0.1;
  EXPECT_TRUE(contact_problem(c).has_value());
}

}  // namespace
}  // namespace inertigrasp::wrench
