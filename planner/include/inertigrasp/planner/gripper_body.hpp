// The gripper's simple collision body at a grasp, in the object frame: the
// geometry the collision filter of the seed paper (section IV.B) checks
// against the object and the obstacles, and the reachability filter against
// the table.
//
// Parts, built from (GripperDescription, Grasp):
// - fingertips: one sphere of radius R_f at each fingertip centre;
// - links: one capsule per fingertip, of radius finger_radius, on the
//   segment from the fingertip centre c to c + finger_length Z_G (its lower
//   cap lies inside the fingertip sphere since finger_radius <= R_f);
// - palm: a box with the grasp frame's axes and extents palm_size (along
//   X_G, Y_G, Z_G), its lower face at z_G = finger_length above the
//   fingertips' mean height in G (0 for a well-formed grasp), centred in x_G,
//   y_G on the mean of the fingertip centres (the fingers' projection).
// The paper's double finger is modelled as two capsules, one per tip, not as
// one box spanning both: the fingers' shapes then do not depend on the kind,
// and the web between the two links (which a real double finger has) is left
// out; for R = 22 mm and 6 mm links that web is a 10 mm gap between two
// 12 mm cylinders, which objects thinner than 1 cm could enter.
#pragma once

#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace inertigrasp::planner {

struct Sphere {
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};
  double radius = 0.0;
};

/// Points within `radius` of the segment [a, b].
struct Capsule {
  Eigen::Vector3d a{Eigen::Vector3d::Zero()};
  Eigen::Vector3d b{Eigen::Vector3d::Zero()};
  double radius = 0.0;
};

/// The box X_OB * [-half_extents, half_extents].
struct OrientedBox {
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents{Eigen::Vector3d::Zero()};
};

enum class GripperPartKind { Fingertip, Link, Palm };
[[nodiscard]] const char* to_string(GripperPartKind kind);

/// A part of the body: its kind and index (fingertip i and link i belong to
/// contact i; the palm has index 0).
struct GripperPart {
  GripperPartKind kind = GripperPartKind::Palm;
  int index = 0;
  friend bool operator==(const GripperPart&, const GripperPart&) = default;
};

/// "fingertip 1", "link 0", "palm".
[[nodiscard]] std::string to_string(const GripperPart& part);

struct GripperBody {
  std::vector<Sphere> fingertips;  ///< same order as Grasp::fingertip_centers
  std::vector<Capsule> links;      ///< link i rises from fingertip i
  OrientedBox palm;
};

/// The body of `gripper` placed at `grasp`, in the object frame. Throws
/// InputError when the grasp does not have gripper.fingertips() fingertip
/// centres, a centre is not finite, or X_OG is not a rigid pose. The
/// description is assumed validated (validate(GripperDescription)).
[[nodiscard]] GripperBody gripper_body(const GripperDescription& gripper, const Grasp& grasp);

/// Lowest z_O over the whole body (for the table test).
[[nodiscard]] double lowest_point_z(const GripperBody& body);

/// The 8 corners of a box, in the object frame.
[[nodiscard]] std::vector<Eigen::Vector3d> box_corners(const OrientedBox& box);

}  // namespace inertigrasp::planner
