#include "obstacles.hpp"

#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace inertigrasp::bench {
namespace {

/// Uniform doubles in [0, 1) from std::mt19937_64, whose output sequence
/// the standard fixes, so a seed gives the same placement everywhere (the
/// standard's distributions are implementation-defined).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

Eigen::Vector3d random_direction(Uniform& uniform) {
  const double z = 2.0 * uniform() - 1.0;
  const double phi = 2.0 * std::numbers::pi * uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// Shoemake's uniform random rotation (Graphics Gems III, 1992).
Eigen::Matrix3d random_rotation(Uniform& uniform) {
  const double u1 = uniform(), u2 = 2.0 * std::numbers::pi * uniform(), u3 = 2.0 * std::numbers::pi * uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3))
      .normalized()
      .toRotationMatrix();
}

}  // namespace

std::vector<Eigen::Isometry3d> random_box_poses(const geometry::TriangleMesh& object_mesh,
                                                const Eigen::Vector3d& center_of_mass, const ObstacleSpec& spec,
                                                std::uint64_t seed) {
  Uniform uniform(seed);
  std::vector<Eigen::Isometry3d> poses;
  for (std::uint64_t i = 0; i < spec.count; ++i) {
    const Eigen::Vector3d u = random_direction(uniform);
    const Eigen::Matrix3d R = random_rotation(uniform);
    double object_support = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : object_mesh.vertices) object_support = std::max(object_support, (v - center_of_mass).dot(u));
    const Eigen::Vector3d local = R.transpose() * u;
    const double box_support = 0.5 * (std::abs(local.x()) * spec.size[0] + std::abs(local.y()) * spec.size[1] +
                                      std::abs(local.z()) * spec.size[2]);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = center_of_mass + (object_support + spec.distance + box_support) * u;
    poses.push_back(X);
  }
  return poses;
}

geometry::TriangleMesh box_mesh(const std::array<double, 3>& size) {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * size[0], (i & 2 ? 0.5 : -0.5) * size[1],
                               (i & 4 ? 0.5 : -0.5) * size[2]);
  // Counter-clockwise seen from outside (corner bit k set = + side of axis k).
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

ObstacleEnvironment make_environment(const std::optional<ObstacleSpec>& spec,
                                     const std::shared_ptr<const geometry::GraspObject>& object,
                                     const planner::GripperDescription& gripper, std::uint64_t seed) {
  ObstacleEnvironment out;
  if (!spec) return out;
  if (spec->kind == "random-box") {
    const std::vector<Eigen::Isometry3d> poses =
        random_box_poses(object->mesh(), object->mass().center_of_mass, *spec, seed);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      planner::Obstacle obstacle;
      obstacle.name = spec->name + "-" + std::to_string(i);
      obstacle.mesh = box_mesh(spec->size);
      obstacle.X_OB = poses[i];
      out.environment.obstacles.push_back(std::move(obstacle));
    }
    return out;
  }
  const Eigen::Vector3d offset(spec->offset[0], spec->offset[1], spec->offset[2]);
  if (spec->kind == "table") {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : object->mesh().vertices) lowest = std::min(lowest, v.z());
    out.environment.table_height = lowest + spec->height;
    return out;
  }
  planner::Obstacle obstacle;
  obstacle.name = spec->name;
  obstacle.mesh = box_mesh(spec->size);
  if (spec->kind == "box") {
    obstacle.X_OB = Eigen::Isometry3d::Identity();
    obstacle.X_OB.translation() = object->mass().center_of_mass + offset;
  } else {  // palm-box: on the palm of the obstacle-free plan's first grasp
    planner::PlanOptions options;
    options.generator = "inertia";
    options.max_grasps = 1;
    options.stop_when_found = true;
    options.threads = 1;
    const planner::PlanResult free = planner::plan(object, gripper, planner::Environment{}, options);
    if (free.grasps.empty()) {
      out.problem = "palm-box: the obstacle-free inertia plan found no grasp to place the box on";
      return out;
    }
    const planner::GripperBody body = planner::gripper_body(gripper, free.grasps.front().grasp);
    obstacle.X_OB = body.palm.X_OB;
    obstacle.X_OB.translation() += body.palm.X_OB.linear() * offset;
  }
  out.environment.obstacles.push_back(std::move(obstacle));
  return out;
}

}  // namespace inertigrasp::bench
