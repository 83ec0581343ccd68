// The robot options of `plan` (robot_setup.hpp): --robot NAME|FILE.urdf,
// --robot-base x,y,z[,qw,qx,qy,qz], --home q1,...,qn, --pregrasp-distance D,
// --robot-time-budget S, turned into a planner::RobotSetup for one object.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/robot_setup.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace inertigrasp::apps {

struct RobotArgs {
  std::string robot;       ///< empty: no robot
  std::string base;        ///< empty: beside the object (robot_setup_for)
  std::string home;        ///< empty: the built-in arm's home, else the middle of the limits
  double pregrasp_distance = 0.10;
  double time_budget = 2.0;
};

void add_robot_options(CLI::App& cmd, RobotArgs& args);

/// The setup for this object, or nullopt without --robot. The default base
/// stands on the table (or at the object's lowest point) 0.45 m from the
/// object's centre of mass along -x_O, facing +x_O. InputError for a bad
/// name, file, pose or configuration.
[[nodiscard]] std::optional<planner::RobotSetup> robot_setup_for(const RobotArgs& args,
                                                                 const geometry::GraspObject& object,
                                                                 std::optional<double> table_height);

}  // namespace inertigrasp::apps
