// validate(SimulationOptions) and the enum names (simulation_options.hpp, trial.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/simulation/simulation_options.hpp>
#include <inertigrasp/simulation/trial.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace inertigrasp::simulation {
namespace {

std::string text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void positive(double x, const char* field) {
  if (!(std::isfinite(x) && x > 0.0))
    throw InputError(std::string("simulation option ") + field + " " + text(x) + " (accepted: a finite number > 0)");
}

void non_negative(double x, const char* field) {
  if (!(std::isfinite(x) && x >= 0.0))
    throw InputError(std::string("simulation option ") + field + " " + text(x) + " (accepted: a finite number >= 0)");
}

void at_least(int x, int lo, const char* field) {
  if (x < lo)
    throw InputError(std::string("simulation option ") + field + " " + std::to_string(x) + " (accepted: an integer >= " +
                     std::to_string(lo) + ")");
}

void validate(const SolverSettings& s) {
  positive(s.timestep, "solver.timestep");
  at_least(s.iterations, 1, "solver.iterations");
  positive(s.tolerance, "solver.tolerance");
  at_least(s.noslip_iterations, 0, "solver.noslip_iterations");
  positive(s.noslip_tolerance, "solver.noslip_tolerance");
  positive(s.impratio, "solver.impratio");
  for (const auto& [solref, name] : {std::pair{s.contact_solref, "solver.contact_solref"},
                                     std::pair{s.coupling_solref, "solver.coupling_solref"}}) {
    if (!(std::isfinite(solref[0]) && solref[0] >= 2.0 * s.timestep))
      throw InputError(std::string("simulation option ") + name + " time constant " + text(solref[0]) +
                       " (accepted: a finite number >= 2 timestep = " + text(2.0 * s.timestep) + ")");
    positive(solref[1], name);
  }
  const auto& imp = s.contact_solimp;
  if (!(imp[0] > 0.0 && imp[0] <= imp[1] && imp[1] < 1.0))
    throw InputError("simulation option solver.contact_solimp dmin " + text(imp[0]) + ", dmax " + text(imp[1]) +
                     " (accepted: 0 < dmin <= dmax < 1)");
  positive(imp[2], "solver.contact_solimp width");
  if (!(imp[3] > 0.0 && imp[3] < 1.0))
    throw InputError("simulation option solver.contact_solimp midpoint " + text(imp[3]) + " (accepted: in (0, 1))");
  if (!(std::isfinite(imp[4]) && imp[4] >= 1.0))
    throw InputError("simulation option solver.contact_solimp power " + text(imp[4]) + " (accepted: >= 1)");
  non_negative(s.contact_margin, "solver.contact_margin");
  at_least(s.max_contacts, 1, "solver.max_contacts");
  at_least(s.max_constraint_rows, 1, "solver.max_constraint_rows");
  at_least(s.stack_size, 1000, "solver.stack_size");
}

void validate(const HandSettings& h) {
  positive(h.palm_mass, "hand.palm_mass");
  positive(h.finger_mass, "hand.finger_mass");
  non_negative(h.finger_armature, "hand.finger_armature");
  positive(h.closing_speed, "hand.closing_speed");
  positive(h.opening_clearance, "hand.opening_clearance");
  non_negative(h.travel_past_contact, "hand.travel_past_contact");
  positive(h.drive_frequency, "hand.drive_frequency");
  positive(h.drive_damping_ratio, "hand.drive_damping_ratio");
}

void validate(const ProtocolOptions& p) {
  positive(p.grip_force, "protocol.grip_force");
  positive(p.close_time, "protocol.close_time");
  positive(p.stall_speed, "protocol.stall_speed");
  non_negative(p.stall_time, "protocol.stall_time");
  non_negative(p.settle_time, "protocol.settle_time");
  if (!p.gravity_G.allFinite())
    throw InputError("simulation option protocol.gravity_G is not finite (accepted: a finite vector, m/s^2)");
  non_negative(p.gravity_ramp_time, "protocol.gravity_ramp_time");
  non_negative(p.gravity_hold_time, "protocol.gravity_hold_time");
  non_negative(p.lift_height, "protocol.lift_height");
  positive(p.lift_time, "protocol.lift_time");
  non_negative(p.shake_amplitude, "protocol.shake_amplitude");
  positive(p.shake_frequency, "protocol.shake_frequency");
  at_least(p.shake_cycles, 0, "protocol.shake_cycles");
  non_negative(p.twist_amplitude, "protocol.twist_amplitude");
  non_negative(p.hold_time, "protocol.hold_time");
  positive(p.max_translation, "protocol.max_translation");
  positive(p.max_rotation, "protocol.max_rotation");
}

}  // namespace

void validate(const SimulationOptions& options) {
  validate(options.solver);
  validate(options.hand);
  validate(options.protocol);
  at_least(options.trajectory_every, 0, "trajectory_every");
}

const char* to_string(HandDrive drive) {
  switch (drive) {
    case HandDrive::FreeJoint: return "free-joint";
    case HandDrive::Mocap: return "mocap";
  }
  return "?";
}

const char* to_string(ProtocolPhase phase) {
  switch (phase) {
    case ProtocolPhase::Close: return "close";
    case ProtocolPhase::Settle: return "settle";
    case ProtocolPhase::Gravity: return "gravity";
    case ProtocolPhase::Lift: return "lift";
    case ProtocolPhase::ShakeX: return "shake-x";
    case ProtocolPhase::ShakeY: return "shake-y";
    case ProtocolPhase::ShakeZ: return "shake-z";
    case ProtocolPhase::Twist: return "twist";
    case ProtocolPhase::Hold: return "hold";
  }
  return "?";
}

const char* to_string(TrialStatus status) {
  switch (status) {
    case TrialStatus::Completed: return "completed";
    case TrialStatus::ModelRejected: return "model-rejected";
    case TrialStatus::Unstable: return "unstable";
  }
  return "?";
}

}  // namespace inertigrasp::simulation
