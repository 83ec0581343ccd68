// The environment of a configuration's obstacle spec (config.hpp lists the
// kinds): a box on the palm of the grasp nearest the centre of mass (the
// seed paper's Figs. 3-4: with an obstacle there, does the planner find
// another grasp?), a box at a given place, or a table under the object.
#pragma once

#include "config.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <optional>
#include <string>

namespace inertigrasp::bench {

struct ObstacleEnvironment {
  planner::Environment environment;
  /// Set when the obstacle could not be placed (palm-box on an object whose
  /// obstacle-free inertia plan finds no grasp): the runs record it as an error.
  std::optional<std::string> problem;
};

/// Empty environment for no spec. palm-box runs one obstacle-free inertia
/// plan (li-geometric or lp-margin as the planner defaults, first grasp only).
[[nodiscard]] ObstacleEnvironment make_environment(const std::optional<ObstacleSpec>& spec,
                                                   const std::shared_ptr<const geometry::GraspObject>& object,
                                                   const planner::GripperDescription& gripper);

/// A closed, outward box mesh of these extents centred at the origin.
[[nodiscard]] geometry::TriangleMesh box_mesh(const std::array<double, 3>& size);

}  // namespace inertigrasp::bench
