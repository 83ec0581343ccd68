#include <inertigrasp/planner/gripper.hpp>

namespace inertigrasp::planner {

const char* to_string(GripperKind kind) {
  switch (kind) {
    case GripperKind::TwoFingerThreeContact: return "two-finger-three-contact";
    case GripperKind::ParallelJaw: return "parallel-jaw";
    case GripperKind::ThreeFinger: return "three-finger";
  }
  return "unknown";
}

std::optional<GripperKind> parse_gripper_kind(const std::string& text) {
  for (GripperKind kind : {GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw, GripperKind::ThreeFinger})
    if (text == to_string(kind)) return kind;
  return std::nullopt;
}

int GripperDescription::fingertips() const { return kind == GripperKind::ParallelJaw ? 2 : 3; }

}  // namespace inertigrasp::planner
