// Reading a robot arm from a URDF description (parsed by urdfdom 3.0).
//
// Accepted: one tree of links joined by revolute, continuous, prismatic and
// fixed joints (revolute and prismatic ones with <limit lower upper>); link
// <collision> elements with boxes, cylinders, spheres and meshes. Mesh files
// are read by geometry::import_mesh, relative paths resolved against the
// URDF file's folder (or RobotLoadOptions::mesh_directory for a string),
// `file://` URIs as plain paths; `package://` URIs are refused (resolving
// them needs a ROS package path). <visual>, <inertial>, dynamics, safety and
// transmissions are ignored.
//
// The chain: from the root link (the base) to the tool link, named by
// RobotLoadOptions::tool_link, or else the tree's only leaf. Movable joints
// off the chain are frozen (robot_model.hpp).
//
// Every problem throws one InputError line naming the file and what is
// wrong: XML or URDF syntax (urdfdom's own message), a link a joint names
// that does not exist, two roots, a link with two parents or a cycle, a
// non-finite number, limits with lower > upper, a zero joint axis, a
// non-positive shape size, a planar, floating or mimic joint, a mesh file
// that is missing or unreadable, a package:// URI, a tool link that does not
// exist or is the root, no tool link named when the tree has several leaves
// (the chain is ambiguous), a chain with no movable joint.
//
// urdfdom reports errors through console_bridge's process-wide log; the
// loader swaps in its own handler while it parses (under a lock of its own)
// to put those messages into the InputError, so a concurrent console_bridge
// user elsewhere in the process may see its messages land there for that
// moment.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::robot {

struct RobotLoadOptions {
  /// The chain's last link; empty: the only leaf of the tree.
  std::string tool_link;
  /// Configurations sampled (uniformly within the limits) to find the link
  /// pairs in collision in every one of them, which self-collision checks
  /// then skip (AllowedReason::AlwaysInCollision). 0 skips the search.
  int acm_samples = 1000;
  std::uint64_t acm_seed = 1;
  /// Further link pairs (by name) self-collision checks skip.
  std::vector<std::pair<std::string, std::string>> allowed_link_pairs;
  /// Folder relative mesh paths are resolved against when the URDF comes
  /// from a string; empty: such meshes are refused.
  std::filesystem::path mesh_directory;
};

/// Reads a URDF file. Throws InputError naming the file on any problem.
[[nodiscard]] RobotModel load_robot(const std::filesystem::path& file, const RobotLoadOptions& options = {});

/// Parses URDF text; `source` names it in messages (a file name).
[[nodiscard]] RobotModel parse_robot_urdf(const std::string& urdf, const std::string& source,
                                          const RobotLoadOptions& options = {});

}  // namespace inertigrasp::robot
