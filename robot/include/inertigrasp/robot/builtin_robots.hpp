// The arms the library carries: URDF files in robot/urdf/, compiled into the
// library so that they load from any working directory.
//
// - "pa10" (the default): a PA10-like 6-axis arm with the link lengths of
//   the seed paper's Move3D model (shoulder 0.317 m above the base, upper
//   arm 0.450 m, forearm 0.480 m, wrist centre to flange 0.070 m); spherical
//   wrist, so the analytic IK solver applies.
// - "pa10-7": the 7-axis variant (S-R-S: a redundant upper-arm roll).
// - "panda": a Panda-like 7-axis arm from Franka's modified-DH table and
//   joint limits (no spherical wrist: numeric IK).
// Each has simple cylinders as collision shapes and its tool link named
// "flange". docs/robot.md gives the sources, the zero postures and the
// allowed-collision pairs found by sampling.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>
#include <inertigrasp/robot/urdf_loader.hpp>

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace inertigrasp::robot {

/// "pa10", "pa10-7", "panda", in that order.
[[nodiscard]] std::vector<std::string> builtin_robot_names();

/// The default arm: "pa10".
[[nodiscard]] std::string default_robot_name();

/// The URDF text of a built-in arm; InputError listing the names otherwise.
[[nodiscard]] std::string_view builtin_robot_urdf(const std::string& name);

/// The built-in arm of that name (tool link "flange"), loaded with
/// `options` (its tool_link and mesh_directory are ignored). Throws
/// InputError listing the names when there is none.
[[nodiscard]] RobotModel builtin_robot(const std::string& name = "pa10", const RobotLoadOptions& options = {});

/// A collision-free, non-singular configuration to start motions from: pa10
/// (0, 0, pi/2, 0, pi/2, 0) and pa10-7 (0, 0, 0, pi/2, 0, pi/2, 0), the
/// forearm horizontal and the flange pointing down; panda Franka's "ready"
/// pose (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4).
[[nodiscard]] Eigen::VectorXd builtin_robot_home(const std::string& name);

/// A built-in name, else a URDF file path; InputError when it is neither.
[[nodiscard]] RobotModel robot_by_name_or_file(const std::string& name_or_file, const RobotLoadOptions& options = {});

}  // namespace inertigrasp::robot
