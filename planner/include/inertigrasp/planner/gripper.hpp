// Gripper descriptions: the fingertip geometry the grasp generators need and
// the simple collision body (fingertip spheres, finger links as capsules, the
// palm as a box) the collision filter checks.
//
// Kinds:
// - two-finger-three-contact: the seed paper's gripper (its Fig. 2): one
//   finger carrying two spherical fingertips a distance R (finger_spacing)
//   apart along Y_G, opposed along X_G by one fingertip.
// - parallel-jaw: two opposed fingertips (a Franka-like gripper; hard or soft
//   finger contacts).
// - three-finger: three fingertips in the grasp plane at 120 degrees
//   (Borst's generator).
// Geometry in the grasp frame G (grasp.hpp): fingertip centres lie in the
// plane z = 0; each finger is a capsule from its fingertip centre up to the
// palm at z = finger_length; the palm is a box centred on the Z_G axis whose
// lower face is at z = finger_length. Lengths in metres.
#pragma once

#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::planner {

enum class GripperKind { TwoFingerThreeContact, ParallelJaw, ThreeFinger };

[[nodiscard]] const char* to_string(GripperKind kind);
[[nodiscard]] std::optional<GripperKind> parse_gripper_kind(const std::string& text);

struct GripperDescription {
  std::string name = "two-finger-three-contact";
  GripperKind kind = GripperKind::TwoFingerThreeContact;
  // Defaults sized for a human-scale hand.
  double fingertip_radius = 0.008;  ///< R_f, spherical fingertips
  double finger_spacing = 0.022;    ///< R: distance between the double finger's tip centres
  double min_opening = 0.0;         ///< min distance between opposing fingertip centres
  double max_opening = 0.11;        ///< max distance between opposing fingertip centres
  double finger_length = 0.07;      ///< fingertip centre to the palm's lower face, along +Z_G
  double finger_radius = 0.006;     ///< finger link capsules (< fingertip_radius)
  Eigen::Vector3d palm_size{0.09, 0.09, 0.03};  ///< palm box extents along X_G, Y_G, Z_G
  wrench::ContactModel contact_model = wrench::ContactModel::HardFinger;
  double torsional_mu = 0.0;  ///< soft-finger torsional coefficient (a length)

  /// Number of fingertips (= contacts) of this kind: 3, 2 or 3.
  [[nodiscard]] int fingertips() const;
};

}  // namespace inertigrasp::planner
