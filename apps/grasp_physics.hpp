// Executing grasps in MuJoCo for `inertigrasp simulate` and `plan
// --simulate`: the trials (simulation/simulator.hpp), their `physics`
// record per grasp (stable keys, docs/cli.md), the `simulation` record of
// every setting, and the table.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::apps {

struct PhysicsArgs {
  std::optional<double> density;  ///< kg/m^3; neither this nor mass: simulation::default_density
  std::optional<double> mass;     ///< kg, instead of a density
  std::string cache;              ///< folder keeping decompositions between runs ("" none)
  int threads = 0;                ///< 0: all
  int trajectory_every = 0;       ///< record the object's pose every N steps (0: none)
};

/// Executes `grasps` (grasps[i] is plan["grasps"][i]) on `object` with
/// `gripper`; adds `physics` to each of those plan entries and the
/// top-level `simulation` record; prints the table unless `quiet`. Errors
/// about a grasp start with `where` (the plan file, or the mesh planned).
void add_physics(nlohmann::json& plan, const geometry::GraspObject& object, const planner::GripperDescription& gripper,
                 const std::vector<planner::Grasp>& grasps, const PhysicsArgs& args, bool quiet,
                 const std::string& where, std::chrono::steady_clock::time_point start);

/// What a plan file records of the simulated object: {"density": D | null,
/// "mass": M | null}, the default density when neither is given.
[[nodiscard]] nlohmann::json physics_object_json(const PhysicsArgs& args);

}  // namespace inertigrasp::apps
