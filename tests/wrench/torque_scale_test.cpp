#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace inertigrasp::wrench {
namespace {

// A 1 x 2 x 3 box [0,1]x[0,2]x[0,3] as 12 triangles (only vertices matter here).
geometry::TriangleMesh box123() {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1, 2 * ((i >> 1) & 1), 3 * ((i >> 2) & 1));
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

TEST(TorqueScale, PoliciesOnABox) {
  const auto mesh = box123();
  const Eigen::Vector3d cm(0.5, 1.0, 1.5);
  const double mass = 6.0;
  const Eigen::Matrix3d inertia = Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal();
  EXPECT_NEAR(torque_scale(TorqueScalePolicy::MaxRadius, mesh, cm, inertia, mass).value, std::sqrt(3.5), 1e-15);
  EXPECT_DOUBLE_EQ(torque_scale(TorqueScalePolicy::BoundingBoxMedian, mesh, cm, inertia, mass).value, 2.0);
  EXPECT_NEAR(torque_scale(TorqueScalePolicy::Gyration, mesh, cm, inertia, mass).value, std::sqrt(14.0 / 12.0),
              1e-15);
  EXPECT_EQ(torque_scale(TorqueScalePolicy::Gyration, mesh, cm, inertia, mass).policy,
            TorqueScalePolicy::Gyration);
}

TEST(TorqueScale, ParsingAndValidation) {
  EXPECT_EQ(parse_torque_scale_policy("bbox-median"), TorqueScalePolicy::BoundingBoxMedian);
  EXPECT_FALSE(parse_torque_scale_policy("median").has_value());
  EXPECT_THROW((void)given_torque_scale(-1.0), InputError);
  EXPECT_THROW((void)given_torque_scale(std::nan("")), InputError);
  EXPECT_THROW((void)torque_scale(TorqueScalePolicy::Given, box123(), {}, {}, 1.0), InputError);
  EXPECT_THROW((void)torque_scale(TorqueScalePolicy::MaxRadius, {}, {}, {}, 1.0), InputError);
}

}  // namespace
}  // namespace inertigrasp::wrench
