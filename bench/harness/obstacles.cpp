#include "obstacles.hpp"

#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <algorithm>
#include <limits>

namespace inertigrasp::bench {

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
                                     const planner::GripperDescription& gripper) {
  ObstacleEnvironment out;
  if (!spec) return out;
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
