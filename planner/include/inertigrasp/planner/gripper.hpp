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
// palm at z = finger_length; the palm is a box centred on the fingers'
// projection whose lower face is at z = finger_length (gripper_body.hpp
// builds that body in the object frame). Lengths in metres.
//
// What the openings bound (the generators enforce them): for the two-finger
// kinds, the distance from the opposing fingertip's centre to the midpoint
// of the double finger's two centres (the paper's |P3' - mid(P1', P2')|), or
// between the two jaws' centres; for three-finger, the diameter of the circle
// through the three fingertip centres.
//
// Descriptions come from a built-in name (`builtin_gripper`) or a JSON file
// (`load_gripper`, planner/grippers/*.json are the built-ins as files):
//   { "name": "...", "kind": "two-finger-three-contact" | "parallel-jaw" |
//     "three-finger", "fingertip_radius": m, "finger_spacing": m,
//     "min_opening": m, "max_opening": m, "finger_length": m,
//     "finger_radius": m, "palm_size": [x, y, z] m,
//     "contact_model": "frictionless" | "hard-finger" | "soft-finger",
//     "mu": -, "torsional_mu": m, "description": "..." }
// Required: kind, fingertip_radius, max_opening, finger_length,
// finger_radius, palm_size, and finger_spacing for two-finger-three-contact;
// the others default to min_opening 0, contact_model hard-finger, mu 0.5,
// torsional_mu 0, finger_spacing 0 (other kinds), name the file's stem.
// Unknown keys are refused so that a misspelt key is not silently ignored.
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
  double max_opening = 0.15;        ///< max distance between opposing fingertip centres (a hand's span)
  double finger_length = 0.07;      ///< fingertip centre to the palm's lower face, along +Z_G
  double finger_radius = 0.006;     ///< finger link capsules (< fingertip_radius)
  Eigen::Vector3d palm_size{0.09, 0.09, 0.03};  ///< palm box extents along X_G, Y_G, Z_G
  wrench::ContactModel contact_model = wrench::ContactModel::HardFinger;
  double torsional_mu = 0.0;  ///< soft-finger torsional coefficient (a length)
  double mu = 0.5;            ///< Coulomb coefficient of the fingertip material (added by "gripper")
  std::string description;    ///< free text, for reports

  /// Number of fingertips (= contacts) of this kind: 3, 2 or 3.
  [[nodiscard]] int fingertips() const;

  friend bool operator==(const GripperDescription&, const GripperDescription&) = default;
};

/// Throws InputError (one line: the field, its value, what is accepted)
/// unless the description is usable: R_f finite and > 0; for
/// two-finger-three-contact finger_spacing >= 2 R_f (the double finger's tips
/// must not overlap), for the other kinds finger_spacing finite and >= 0;
/// 0 <= min_opening <= max_opening and max_opening > 2 R_f (room for two
/// fingertips); finger_length > R_f (the palm must not cut the fingertips);
/// 0 < finger_radius <= R_f; every palm size finite and > 0; mu, torsional_mu
/// finite and >= 0; a non-empty name.
void validate(const GripperDescription& gripper);

/// Names of the built-in descriptions, in a fixed order:
/// "two-finger-three-contact", "parallel-jaw", "three-finger".
[[nodiscard]] std::vector<std::string> builtin_gripper_names();

/// The built-in description of that name; InputError listing the names otherwise.
[[nodiscard]] GripperDescription builtin_gripper(const std::string& name);

/// Parses and validates a JSON description (format above). `source` names
/// the text in messages (a file name); `default_name` is used when the text
/// has no "name". Throws InputError naming the source and the key.
[[nodiscard]] GripperDescription parse_gripper_json(const std::string& text, const std::string& source,
                                                    const std::string& default_name);

/// Reads a JSON description file; InputError naming the file on any problem.
[[nodiscard]] GripperDescription load_gripper(const std::filesystem::path& file);

/// A built-in name, else a JSON file path; InputError when it is neither.
[[nodiscard]] GripperDescription gripper_by_name_or_file(const std::string& name_or_file);

/// The description as JSON text (every key written; parse_gripper_json of it
/// gives back an equal description).
[[nodiscard]] std::string to_json(const GripperDescription& gripper);

/// Writes to_json(gripper) to a file; InputError when it cannot be written.
void save_gripper(const GripperDescription& gripper, const std::filesystem::path& file);

}  // namespace inertigrasp::planner
