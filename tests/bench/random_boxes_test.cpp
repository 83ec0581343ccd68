// The harness's random-box obstacles (bench/harness/obstacles.hpp): placed
// independently of any plan, each box lies beyond the plane that supports
// the object in its direction, at the stated gap, so it never touches the
// object; the placement is a function of the seed alone.
#include "obstacles.hpp"

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace inertigrasp::bench {
namespace {

std::shared_ptr<const geometry::GraspObject> box_object() {
  static const auto object = geometry::GraspObject::from_mesh(test::centered_box_mesh({0.04, 0.06, 0.08}),
                                                              geometry::GraspObjectOptions{}, "box");
  return object;
}

ObstacleSpec spec(std::uint64_t count, double distance) {
  ObstacleSpec s;
  s.name = "random";
  s.kind = "random-box";
  s.size = {0.05, 0.02, 0.03};
  s.distance = distance;
  s.count = count;
  return s;
}

std::vector<Eigen::Vector3d> corners(const Eigen::Isometry3d& X, const std::array<double, 3>& size) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& v : box_mesh(size).vertices) out.push_back(X * v);
  return out;
}

TEST(RandomBoxes, EachBoxIsTheStatedGapBeyondTheObjectsSupportPlane) {
  const auto object = box_object();
  const Eigen::Vector3d cm = object->mass().center_of_mass;
  const ObstacleSpec s = spec(40, 0.012);
  const std::vector<Eigen::Isometry3d> poses = random_box_poses(object->mesh(), cm, s, 5);
  ASSERT_EQ(poses.size(), 40u);
  for (const Eigen::Isometry3d& X : poses) {
    EXPECT_TRUE(X.linear().isUnitary(1e-12));
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
    const Eigen::Vector3d u = (X.translation() - cm).normalized();
    double object_max = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : object->mesh().vertices) object_max = std::max(object_max, (v - cm).dot(u));
    double box_min = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& c : corners(X, s.size)) box_min = std::min(box_min, (c - cm).dot(u));
    EXPECT_NEAR(box_min - object_max, s.distance, 1e-12);
    // Hence no point of the box is nearer the object than the gap (checked
    // on the vertices of both, which the slab argument covers exactly).
    for (const Eigen::Vector3d& c : corners(X, s.size))
      for (const Eigen::Vector3d& v : object->mesh().vertices) EXPECT_GE((c - v).norm(), s.distance - 1e-12);
  }
}

TEST(RandomBoxes, DirectionsCoverTheSphere) {
  const auto object = box_object();
  const Eigen::Vector3d cm = object->mass().center_of_mass;
  const std::vector<Eigen::Isometry3d> poses = random_box_poses(object->mesh(), cm, spec(4000, 0.01), 1);
  // Uniform directions: each coordinate's mean is 0 and its mean square 1/3
  // (standard error about 0.009 and 0.0047 for 4000 samples).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), square = Eigen::Vector3d::Zero();
  for (const Eigen::Isometry3d& X : poses) {
    const Eigen::Vector3d u = (X.translation() - cm).normalized();
    mean += u;
    square += u.cwiseProduct(u);
  }
  mean /= 4000.0;
  square /= 4000.0;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean[k], 0.0, 0.04) << k;
    EXPECT_NEAR(square[k], 1.0 / 3.0, 0.02) << k;
  }
}

TEST(RandomBoxes, ThePlacementIsAFunctionOfTheSeed) {
  const auto object = box_object();
  const Eigen::Vector3d cm = object->mass().center_of_mass;
  const auto a = random_box_poses(object->mesh(), cm, spec(3, 0.01), 2);
  const auto b = random_box_poses(object->mesh(), cm, spec(3, 0.01), 2);
  const auto c = random_box_poses(object->mesh(), cm, spec(3, 0.01), 3);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(a[i].isApprox(b[i], 0.0));
    EXPECT_FALSE(a[i].isApprox(c[i], 1e-6));
  }
}

TEST(RandomBoxes, TheEnvironmentNamesEveryBox) {
  const planner::GripperDescription gripper = planner::gripper_by_name_or_file("two-finger-three-contact");
  const ObstacleEnvironment env = make_environment(spec(3, 0.01), box_object(), gripper, 4);
  ASSERT_FALSE(env.problem);
  ASSERT_EQ(env.environment.obstacles.size(), 3u);
  EXPECT_EQ(env.environment.obstacles[2].name, "random-2");
  EXPECT_EQ(env.environment.obstacles[2].mesh.triangles.size(), 12u);
}

}  // namespace
}  // namespace inertigrasp::bench
