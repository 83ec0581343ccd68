// A grasp: the contact points on the object's surface and the grasp frame
// associated with them (seed paper, section III.1), plus where it came from.
//
// Grasp frame G (seed paper, Fig. 2 and sub-algorithm 2): the origin is the
// grasp centre (the midpoint between the opposing fingertip centres, step 6);
// Z_G is the grasp-plane normal (a principal axis of inertia for the
// inertia-guided generator); Y_G runs along the double finger (eq. 5);
// X_G = Y_G x Z_G (eq. 6) is the closing direction, from the double finger
// towards the opposing fingertip. The fingers extend from the grasp plane
// along +Z_G to the palm, so the gripper approaches along -Z_G.
// All positions are in the object frame O (the mesh file's frame after
// scaling), in metres; X_OG maps G coordinates to O coordinates.
#pragma once

#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace inertigrasp::planner {

/// How a generator produced a grasp: enough to regenerate it.
struct GraspOrigin {
  std::string generator;      ///< registry id, e.g. "inertia"
  std::uint64_t sample = 0;   ///< index of the candidate in the generator's sequence
  /// Principal axis used as Z_G (inertia generator; with its random
  /// directions, that column of the candidate's random frame), else -1.
  int axis = -1;
  double tilt_x = 0.0;        ///< rotation of the frame about its X axis, radians
  double tilt_y = 0.0;        ///< rotation about its Y axis, radians
  double roll = 0.0;          ///< rotation about Z (the first ray's direction in the plane), radians
  double offset = 0.0;        ///< shift of the frame origin along the axis from the CM (or box centre), metres
};

struct Grasp {
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  /// One per fingertip: the point on the object's surface, the inward normal
  /// there, mu and the contact model.
  std::vector<wrench::Contact> contacts;
  /// Centre of each spherical fingertip, at distance R_f from the surface
  /// (same order as contacts).
  std::vector<Eigen::Vector3d> fingertip_centers;
  GraspOrigin origin;
};

}  // namespace inertigrasp::planner
