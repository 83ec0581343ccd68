#include "grasp_physics.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/simulation/protocol.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <Eigen/Geometry>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace inertigrasp::apps {
namespace {

using Json = nlohmann::json;

Json optional_number(const std::optional<double>& x) { return x ? Json(*x) : Json(); }

Json to_json(const simulation::Trial& t) {
  Json trajectory = Json::array();
  for (const simulation::HandFramePose& p : t.trajectory)
    trajectory.push_back({p.time, p.p_HO.x(), p.p_HO.y(), p.p_HO.z(), p.q_HO.w(), p.q_HO.x(), p.q_HO.y(), p.q_HO.z()});
  Json physics = {{"success", t.success},
          {"status", simulation::to_string(t.status)},
          {"reason", t.reason},
          {"slip_translation", t.slip_translation},
          {"slip_rotation", t.slip_rotation},
          {"time_of_loss", optional_number(t.time_of_loss)},
          {"phase_of_loss", t.phase_of_loss ? Json(simulation::to_string(*t.phase_of_loss)) : Json()},
          {"contacts_at_end", t.contacts_at_end},
          {"finger_contacts_at_end", t.finger_contacts_at_end},
          {"grip_force", t.grip_force},
          {"finger_normal_forces", t.finger_normal_forces},
          {"fingers_stalled", t.fingers_stalled},
          {"close_seconds", t.close_seconds},
          {"shake_acceleration", t.shake_acceleration},
          {"hand_tracking_error", t.hand_tracking_error},
          {"mass", t.mass},
          {"sim_seconds", t.sim_seconds},
          {"seconds", t.seconds},
          {"steps", t.steps},
          {"pairs_per_step", t.pairs_per_step}};
  if (!t.trajectory.empty()) physics["trajectory"] = trajectory;
  return physics;
}

Json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Every setting the trials ran with (simulation_options.hpp), and the object's.
Json settings_json(const simulation::Simulator& sim, const PhysicsArgs& a, double seconds) {
  const simulation::SimulationOptions& o = sim.options();
  const simulation::SolverSettings& s = o.solver;
  const simulation::HandSettings& h = o.hand;
  const simulation::ProtocolOptions& p = o.protocol;
  const simulation::PreparedObject& object = sim.object();
  const auto& d = object.decomposition();
  Json hausdorff;
  if (const auto& hd = object.hausdorff())
    hausdorff = {{"lower", hd->lower},   {"upper", hd->upper},
                 {"uncovered", hd->uncovered.upper}, {"excess", hd->excess.upper},
                 {"seconds", hd->seconds}};
  return {
      {"engine", "MuJoCo " + simulation::mujoco_version()},
      {"frames", "W = the grasp frame G at time 0; gravity and shakes in G; SI units"},
      {"object",
       {{"mass", object.mass().mass},
        {"density", object.mass().density},
        {"density_given", optional_number(a.density)},
        {"mass_given", optional_number(a.mass)},
        {"center_of_mass", vector_json(object.mass().center_of_mass)},
        {"size", object.size()},
        {"decomposition",
         {{"method", "hacd"},
          {"pieces", d.pieces.size()},
          {"input_triangles", d.input_triangles},
          {"decomposed_triangles", d.decomposed_triangles},
          {"splits", d.splits},
          {"from_cache", object.from_cache()},
          {"dropped_pieces", d.dropped_pieces},
          {"seconds", d.seconds},
          {"hausdorff", hausdorff}}}}},
      {"solver",
       {{"timestep", s.timestep},
        {"integrator", "euler"},
        {"cone", "elliptic"},
        {"solver", "newton"},
        {"iterations", s.iterations},
        {"tolerance", s.tolerance},
        {"noslip_iterations", s.noslip_iterations},
        {"noslip_tolerance", s.noslip_tolerance},
        {"impratio", s.impratio},
        {"contact_solref", s.contact_solref},
        {"contact_solimp", s.contact_solimp},
        {"coupling_solref", s.coupling_solref},
        {"contact_margin", s.contact_margin},
        {"prune_far_pieces", s.prune_far_pieces}}},
      {"hand",
       {{"drive", simulation::to_string(h.drive)},
        {"palm_mass", h.palm_mass},
        {"finger_mass", h.finger_mass},
        {"finger_armature", h.finger_armature},
        {"closing_speed", h.closing_speed},
        {"opening_clearance", h.opening_clearance},
        {"travel_past_contact", h.travel_past_contact},
        {"drive_frequency", h.drive_frequency},
        {"drive_damping_ratio", h.drive_damping_ratio}}},
      {"protocol",
       {{"grip_force", p.grip_force},
        {"close_time", p.close_time},
        {"stall_speed", p.stall_speed},
        {"stall_time", p.stall_time},
        {"settle_time", p.settle_time},
        {"gravity_G", vector_json(p.gravity_G)},
        {"gravity_ramp_time", p.gravity_ramp_time},
        {"gravity_hold_time", p.gravity_hold_time},
        {"lift_height", p.lift_height},
        {"lift_time", p.lift_time},
        {"shake_amplitude", p.shake_amplitude},
        {"shake_frequency", p.shake_frequency},
        {"shake_cycles", p.shake_cycles},
        {"twist_amplitude", p.twist_amplitude},
        {"hold_time", p.hold_time},
        {"max_translation", p.max_translation},
        {"max_rotation", p.max_rotation},
        {"peak_linear_acceleration", simulation::peak_linear_acceleration(p)},
        {"peak_angular_acceleration", simulation::peak_angular_acceleration(p)}}},
      {"trajectory",
       {{"every_steps", o.trajectory_every},
        {"format", "per grasp physics.trajectory: [t, x, y, z, qw, qx, qy, qz], the object frame in the hand frame H"}}},
      {"compile_seconds", sim.compile_seconds()},
      {"total_seconds", seconds}};
}

void print_trials(const std::vector<simulation::Trial>& trials, const simulation::Simulator& sim) {
  const auto& d = sim.object().decomposition();
  std::cout << std::setprecision(4) << "object mass " << sim.object().mass().mass << " kg, " << d.pieces.size()
            << (d.pieces.size() == 1 ? " convex piece" : " convex pieces");
  if (const auto& h = sim.object().hausdorff()) std::cout << " (Hausdorff <= " << h->upper * 1e3 << " mm)";
  std::cout << "\n" << std::left << std::setw(7) << "grasp" << std::setw(10) << "held" << std::right << std::setw(12)
            << "slip mm" << std::setw(12) << "slip deg" << std::setw(10) << "lost at" << std::setw(10) << "phase"
            << std::setw(10) << "contacts" << "\n";
  std::size_t held = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const simulation::Trial& t = trials[i];
    held += t.success ? 1 : 0;
    std::ostringstream lost;
    if (t.time_of_loss) lost << std::fixed << std::setprecision(3) << *t.time_of_loss;
    const std::string verdict = t.status != simulation::TrialStatus::Completed ? simulation::to_string(t.status)
                                : t.success                                   ? "yes"
                                                                              : "no";
    std::cout << std::left << std::setw(7) << i << std::setw(10) << verdict << std::right << std::fixed
              << std::setprecision(2) << std::setw(12) << t.slip_translation * 1e3 << std::setw(12)
              << t.slip_rotation * 180.0 / 3.14159265358979 << std::setw(10) << (lost.str().empty() ? "-" : lost.str())
              << std::setw(10) << (t.phase_of_loss ? simulation::to_string(*t.phase_of_loss) : "-") << std::setw(10)
              << t.contacts_at_end << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  std::cout << held << " of " << trials.size() << " grasps held\n";
}

}  // namespace

void add_physics(Json& plan, const geometry::GraspObject& object, const planner::GripperDescription& gripper,
                 const std::vector<planner::Grasp>& grasps, const PhysicsArgs& args, bool quiet,
                 const std::string& where, std::chrono::steady_clock::time_point start) {
  Json& grasps_json = plan["grasps"];
  if (!grasps_json.is_array() || grasps_json.size() < grasps.size())
    throw std::logic_error("add_physics: fewer grasps in the plan than to simulate");
  simulation::ObjectPhysicsOptions physics;
  physics.density = args.density;
  physics.mass = args.mass;
  physics.cache_directory = args.cache;
  simulation::SimulationOptions options;
  options.trajectory_every = args.trajectory_every;
  const simulation::Simulator simulator(simulation::PreparedObject::prepare(object, physics), gripper, options);
  for (std::size_t i = 0; i < grasps.size(); ++i) try {
      simulator.check(grasps[i]);
    } catch (const InputError& e) {
      throw InputError(where + ": grasps[" + std::to_string(i) + "]: " + e.what());
    }
  const std::vector<simulation::Trial> trials = simulator.run(grasps, args.threads);
  for (std::size_t i = 0; i < trials.size(); ++i) grasps_json[i]["physics"] = to_json(trials[i]);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  plan["simulation"] = settings_json(simulator, args, seconds);
  if (!quiet) print_trials(trials, simulator);
}

Json physics_object_json(const PhysicsArgs& args) {
  if (!args.density && !args.mass) return {{"density", simulation::default_density}, {"mass", nullptr}};
  return {{"density", optional_number(args.density)}, {"mass", optional_number(args.mass)}};
}

}  // namespace inertigrasp::apps
