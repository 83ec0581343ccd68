// scene_xml() (scene_xml.hpp).
#include "scene_xml.hpp"

#include "hand_layout.hpp"

#include <iomanip>
#include <sstream>
#include <vector>

namespace inertigrasp::simulation::detail {
namespace {

// Contacts come only from the explicit pairs (piece, hand geom) of the
// <contact> section (collision="predefined"), which ContactPruning thins
// out per step; geoms take part in no automatic pair.
constexpr const char* no_automatic_pairs = R"( contype="0" conaffinity="0")";

template <std::size_t N>
std::string numbers(const std::array<double, N>& values) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (std::size_t i = 0; i < N; ++i) out << (i ? " " : "") << values[i];
  return out.str();
}

/// A pair's contact parameters: condim, friction (tangent1, tangent2, spin,
/// roll1, roll2), solref, solimp, margin. A fingertip's friction and condim
/// are the grasp contact's, written per trial.
std::string pair_attributes(const SolverSettings& s, double mu) {
  std::ostringstream out;
  out << std::setprecision(17) << R"( condim="3" friction=")" << mu << ' ' << mu << R"( 0 0 0" solref=")"
      << numbers(s.contact_solref) << R"(" solimp=")" << numbers(s.contact_solimp) << R"(" margin=")"
      << s.contact_margin << '"';
  return out.str();
}

/// Diagonal inertia of a solid box of full sizes a, b, c.
Eigen::Vector3d box_inertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

void write_object(std::ostream& out, const PreparedObject& object) {
  const geometry::MassProperties& m = object.mass();
  const Eigen::Matrix3d& I = m.inertia;
  out << "    <body name=\"" << object_name << "\">\n"
      << "      <freejoint name=\"" << object_name << "\"/>\n"
      << "      <inertial pos=\"" << m.center_of_mass.x() << ' ' << m.center_of_mass.y() << ' '
      << m.center_of_mass.z() << "\" mass=\"" << m.mass << "\" fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' '
      << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
  const auto& pieces = object.decomposition().pieces;
  for (std::size_t k = 0; k < pieces.size(); ++k)
    out << "      <geom name=\"piece" << k << "\" type=\"mesh\" mesh=\"piece" << k
        << '"' << no_automatic_pairs << "/>\n";
  out << "    </body>\n";
}

void write_hand(std::ostream& out, const planner::GripperDescription& gripper, const SimulationOptions& options) {
  const HandSettings& hand = options.hand;
  const Eigen::Vector3d palm_inertia = box_inertia(hand.palm_mass, gripper.palm_size);
  out << "    <body name=\"" << palm_name << '"' << (hand.drive == HandDrive::Mocap ? " mocap=\"true\"" : "") << ">\n";
  if (hand.drive == HandDrive::FreeJoint) out << "      <freejoint name=\"" << palm_name << "\"/>\n";
  out << "      <inertial pos=\"0 0 0\" mass=\"" << hand.palm_mass << "\" diaginertia=\"" << palm_inertia.x() << ' '
      << palm_inertia.y() << ' ' << palm_inertia.z() << "\"/>\n"
      << "      <geom name=\"" << palm_name << "\" type=\"box\" size=\"" << 0.5 * gripper.palm_size.x() << ' '
      << 0.5 * gripper.palm_size.y() << ' ' << 0.5 * gripper.palm_size.z() << '"' << no_automatic_pairs << "/>\n";
  const auto groups = finger_tips(gripper.kind);
  // A finger's inertia: a sphere of the fingertip's radius (the joint is a
  // slide, so only the mass matters to its motion).
  const double finger_inertia = 0.4 * hand.finger_mass * gripper.fingertip_radius * gripper.fingertip_radius;
  for (std::size_t f = 0; f < groups.size(); ++f) {
    const std::string name = finger_name(f);
    // Damping grip_force / closing_speed: a free finger closes at that
    // speed, a stalled one feels none of it. The range is set per trial.
    out << "      <body name=\"" << name << "\">\n"
        << "        <joint name=\"" << name << R"(" type="slide" axis="1 0 0" limited="true" range="-1 1" damping=")"
        << options.protocol.grip_force / hand.closing_speed << "\" armature=\"" << hand.finger_armature << "\"/>\n"
        << "        <inertial pos=\"0 0 0\" mass=\"" << hand.finger_mass << "\" diaginertia=\"" << finger_inertia << ' '
        << finger_inertia << ' ' << finger_inertia << "\"/>\n";
    for (std::size_t k = 0; k < groups[f].size(); ++k) {
      out << "        <geom name=\"" << tip_name(f, k) << "\" type=\"sphere\" size=\"" << gripper.fingertip_radius
          << '"' << no_automatic_pairs << "/>\n"
          << "        <geom name=\"" << link_name(f, k) << "\" type=\"capsule\" size=\"" << gripper.finger_radius << ' '
          << 0.5 * gripper.finger_length << '"' << no_automatic_pairs << "/>\n";
    }
    out << "      </body>\n";
  }
  out << "    </body>\n";
}

}  // namespace

std::string finger_name(std::size_t f) { return "finger" + std::to_string(f); }
std::string tip_name(std::size_t f, std::size_t k) { return finger_name(f) + "_tip" + std::to_string(k); }
std::string link_name(std::size_t f, std::size_t k) { return finger_name(f) + "_link" + std::to_string(k); }

std::string scene_xml(const PreparedObject& object, const planner::GripperDescription& gripper,
                      const SimulationOptions& options) {
  const SolverSettings& s = options.solver;
  std::ostringstream out;
  out << std::setprecision(17);
  out << "<mujoco model=\"inertigrasp\">\n"
      << R"(  <compiler angle="radian" inertiafromgeom="false" boundmass="0" boundinertia="0"/>)" << "\n"
      // Gravity is the object's weight, applied by the simulator as a force
      // on the object alone: the driven hand needs none.
      << "  <option timestep=\"" << s.timestep << R"(" gravity="0 0 0" integrator="Euler" cone="elliptic")"
      << R"( solver="Newton" jacobian="dense" iterations=")" << s.iterations << "\" tolerance=\"" << s.tolerance
      << "\" noslip_iterations=\"" << s.noslip_iterations << "\" noslip_tolerance=\"" << s.noslip_tolerance
      << "\" impratio=\"" << s.impratio << R"(" collision="predefined">)" << "\n"
      << R"(    <flag warmstart="enable" energy="disable"/>)" << "\n"
      << "  </option>\n"
      << "  <size nconmax=\"" << s.max_contacts << "\" njmax=\"" << s.max_constraint_rows << "\" nstack=\""
      << s.stack_size << "\"/>\n"
      << "  <asset>\n";
  const auto& pieces = object.decomposition().pieces;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    // Vertices only: MuJoCo takes their convex hull, which is the piece.
    out << "    <mesh name=\"piece" << k << "\" vertex=\"";
    for (std::size_t v = 0; v < pieces[k].hull.vertices.size(); ++v) {
      const Eigen::Vector3d& p = pieces[k].hull.vertices[v];
      out << (v ? " " : "") << p.x() << ' ' << p.y() << ' ' << p.z();
    }
    out << "\"/>\n";
  }
  out << "  </asset>\n  <worldbody>\n";
  write_object(out, object);
  write_hand(out, gripper, options);
  out << "  </worldbody>\n  <contact>\n";
  std::vector<std::string> hand_geoms{palm_name};
  const auto groups = finger_tips(gripper.kind);
  for (std::size_t f = 0; f < groups.size(); ++f)
    for (std::size_t k = 0; k < groups[f].size(); ++k) {
      hand_geoms.push_back(tip_name(f, k));
      hand_geoms.push_back(link_name(f, k));
    }
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (const std::string& g : hand_geoms)
      out << "    <pair geom1=\"piece" << k << "\" geom2=\"" << g << '"' << pair_attributes(s, gripper.mu) << "/>\n";
  out << "  </contact>\n";
  const std::size_t fingers = finger_tips(gripper.kind).size();
  // One drive for all fingers: every finger's travel equals finger 0's.
  if (fingers > 1) {
    out << "  <equality>\n";
    for (std::size_t f = 1; f < fingers; ++f)
      out << "    <joint joint1=\"" << finger_name(f) << "\" joint2=\"" << finger_name(0)
          << R"(" polycoef="0 1 0 0 0" solref=")" << numbers(s.coupling_solref) << "\"/>\n";
    out << "  </equality>\n";
  }
  out << "  <actuator>\n";
  for (std::size_t f = 0; f < fingers; ++f)
    out << "    <motor name=\"" << finger_name(f) << "\" joint=\"" << finger_name(f)
        << R"(" gear="1" ctrllimited="true" ctrlrange="0 )" << options.protocol.grip_force << "\"/>\n";
  out << "  </actuator>\n</mujoco>\n";
  return out.str();
}

}  // namespace inertigrasp::simulation::detail
