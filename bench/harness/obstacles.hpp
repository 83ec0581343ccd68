// The environment of a configuration's obstacle spec (config.hpp lists the
// kinds): a box on the palm of the grasp nearest the centre of mass (the
// seed paper's Figs. 3-4: with an obstacle there, does the planner find
// another grasp?), a box at a given place, a table under the object, or
// boxes around the object placed independently of any plan, at random.
#pragma once

#include "config.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::bench {

struct ObstacleEnvironment {
  planner::Environment environment;
  /// Set when the obstacle could not be placed (palm-box on an object whose
  /// obstacle-free inertia plan finds no grasp): the runs record it as an error.
  std::optional<std::string> problem;
};

/// Empty environment for no spec. palm-box runs one obstacle-free inertia
/// plan (li-geometric or lp-margin as the planner defaults, first grasp
/// only); random-box draws its boxes from `seed` (the run's seed), the
/// other kinds ignore it.
[[nodiscard]] ObstacleEnvironment make_environment(const std::optional<ObstacleSpec>& spec,
                                                   const std::shared_ptr<const geometry::GraspObject>& object,
                                                   const planner::GripperDescription& gripper, std::uint64_t seed);

/// The spec.count poses (box frame in the object frame) of a random-box
/// spec for `seed`: see config.hpp. The box of extents spec.size centred at
/// each pose lies beyond the plane that supports the object in its
/// direction u, spec.distance away from it.
[[nodiscard]] std::vector<Eigen::Isometry3d> random_box_poses(const geometry::TriangleMesh& object_mesh,
                                                              const Eigen::Vector3d& center_of_mass,
                                                              const ObstacleSpec& spec, std::uint64_t seed);

/// A closed, outward box mesh of these extents centred at the origin.
[[nodiscard]] geometry::TriangleMesh box_mesh(const std::array<double, 3>& size);

}  // namespace inertigrasp::bench
