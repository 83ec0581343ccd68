// Built-in gripper descriptions and their validation (gripper.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <cmath>
#include <sstream>

namespace inertigrasp::planner {
namespace {

[[noreturn]] void refuse(const GripperDescription& gripper, const std::string& field, double value,
                         const std::string& accepted) {
  std::ostringstream message;
  message.precision(17);
  message << "gripper '" << gripper.name << "': " << field << " = " << value << " is not accepted; " << accepted;
  throw InputError(message.str());
}

// The seed paper's gripper (its Fig. 2), sized for a human-scale hand: two
// 8 mm fingertips 22 mm apart on the double finger, up to 15 cm of opening
// (a 12 cm object fits between the fingertips, as in the paper's Table I).
GripperDescription two_finger_three_contact() {
  GripperDescription g;  // the struct's defaults are this gripper
  g.description = "seed paper (Fig. 2): a double finger with two spherical tips opposed by one fingertip";
  return g;
}

// A Franka-Hand-like parallel jaw: 80 mm stroke between the pads (so the
// centres of 8 mm tips are 16 mm further apart), 54 mm fingers, a palm long
// along the closing direction; rubber pads modelled as soft fingers.
GripperDescription parallel_jaw() {
  GripperDescription g;
  g.name = "parallel-jaw";
  g.kind = GripperKind::ParallelJaw;
  g.fingertip_radius = 0.008;
  g.finger_spacing = 0.0;
  g.min_opening = 0.016;
  g.max_opening = 0.096;
  g.finger_length = 0.054;
  g.finger_radius = 0.007;
  g.palm_size = {0.204, 0.063, 0.06};
  g.contact_model = wrench::ContactModel::SoftFinger;
  g.torsional_mu = 0.005;
  g.mu = 0.5;
  g.description = "Franka-like parallel jaw, two opposed soft-finger contacts";
  return g;
}

// A Barrett-like three-finger hand with fingertips at 120 degrees in the
// grasp plane (Borst's generator); openings bound the fingertip circle's
// diameter.
GripperDescription three_finger() {
  GripperDescription g;
  g.name = "three-finger";
  g.kind = GripperKind::ThreeFinger;
  g.fingertip_radius = 0.01;
  g.finger_spacing = 0.0;
  g.min_opening = 0.0;
  g.max_opening = 0.15;
  g.finger_length = 0.08;
  g.finger_radius = 0.008;
  g.palm_size = {0.12, 0.12, 0.05};
  g.contact_model = wrench::ContactModel::HardFinger;
  g.mu = 0.5;
  g.description = "three fingertips at 120 degrees in the grasp plane (Borst 1999)";
  return g;
}

}  // namespace

void validate(const GripperDescription& g) {
  if (g.name.empty()) throw InputError("gripper: the name is empty; a non-empty name is required");
  const double rf = g.fingertip_radius;
  if (!std::isfinite(rf) || rf <= 0.0) refuse(g, "fingertip_radius", rf, "a finite radius > 0 (metres) is required");
  if (g.kind == GripperKind::TwoFingerThreeContact) {
    if (!std::isfinite(g.finger_spacing) || g.finger_spacing < 2.0 * rf)
      refuse(g, "finger_spacing", g.finger_spacing,
             "the double finger's tips overlap unless finger_spacing >= 2 fingertip_radius = " +
                 std::to_string(2.0 * rf));
  } else if (!std::isfinite(g.finger_spacing) || g.finger_spacing < 0.0) {
    refuse(g, "finger_spacing", g.finger_spacing, "a finite value >= 0 is required (unused by this kind)");
  }
  if (!std::isfinite(g.min_opening) || g.min_opening < 0.0)
    refuse(g, "min_opening", g.min_opening, "a finite value >= 0 is required");
  if (!std::isfinite(g.max_opening) || g.max_opening <= 2.0 * rf)
    refuse(g, "max_opening", g.max_opening,
           "must be finite and > 2 fingertip_radius = " + std::to_string(2.0 * rf) + " (room for two fingertips)");
  if (g.max_opening < g.min_opening)
    refuse(g, "max_opening", g.max_opening, "must be >= min_opening = " + std::to_string(g.min_opening));
  if (!std::isfinite(g.finger_length) || g.finger_length <= rf)
    refuse(g, "finger_length", g.finger_length,
           "must be finite and > fingertip_radius = " + std::to_string(rf) + " (else the palm cuts the fingertips)");
  if (!std::isfinite(g.finger_radius) || g.finger_radius <= 0.0 || g.finger_radius > rf)
    refuse(g, "finger_radius", g.finger_radius,
           "must be finite, > 0 and <= fingertip_radius = " + std::to_string(rf));
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(g.palm_size[axis]) || g.palm_size[axis] <= 0.0)
      refuse(g, std::string("palm_size[") + std::to_string(axis) + "]", g.palm_size[axis],
             "every palm extent must be finite and > 0 (metres)");
  if (!std::isfinite(g.mu) || g.mu < 0.0) refuse(g, "mu", g.mu, "a finite friction coefficient >= 0 is required");
  if (!std::isfinite(g.torsional_mu) || g.torsional_mu < 0.0)
    refuse(g, "torsional_mu", g.torsional_mu, "a finite length >= 0 is required");
}

std::vector<std::string> builtin_gripper_names() {
  return {"two-finger-three-contact", "parallel-jaw", "three-finger"};
}

GripperDescription builtin_gripper(const std::string& name) {
  if (name == "two-finger-three-contact") return two_finger_three_contact();
  if (name == "parallel-jaw") return parallel_jaw();
  if (name == "three-finger") return three_finger();
  std::string names;
  for (const auto& known : builtin_gripper_names()) names += (names.empty() ? "" : ", ") + known;
  throw InputError("gripper '" + name + "' is not a built-in gripper; built-ins: " + names);
}

}  // namespace inertigrasp::planner
