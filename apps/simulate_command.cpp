// `inertigrasp simulate PLAN.json`: the grasps of a plan written by
// `inertigrasp plan --json`, each executed in MuJoCo (simulation/
// simulator.hpp). The object is read again from the file the plan names
// (as written when it exists from here, else beside the plan), scaled by
// object.scale and repaired as `plan` does; the gripper is the plan's,
// by name (--gripper for one that is not built in). The plan comes back
// with `physics` added to each simulated grasp and a top-level `simulation`
// record of every setting, as JSON (--json), and a table on stdout. With
// --decomposition-cache DIR the object's decomposition is kept between runs.
// Obstacles and the table of the plan's environment are not simulated.
#include "cli_checks.hpp"
#include "commands.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/simulation/protocol.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace inertigrasp::apps {
namespace {

struct SimulateArgs {
  std::string plan_file;
  std::optional<std::size_t> grasps;
  std::optional<double> density;
  std::optional<double> mass;
  std::string gripper;
  std::string cache;
  std::string json_file;
  int threads = 0;
  int trajectory_every = 0;
  bool quiet = false;
};

using Json = nlohmann::json;

/// Reads the fields of a plan file, each error naming the file and the
/// place in it.
class PlanReader {
 public:
  explicit PlanReader(std::string file) : file_(std::move(file)) {
    std::ifstream in(file_);
    if (!in) throw InputError(file_ + ": cannot read the plan file");
    try {
      plan_ = Json::parse(in);
    } catch (const Json::exception& e) {
      throw InputError(file_ + ": not valid JSON (" + e.what() + ")");
    }
    if (!plan_.is_object()) throw InputError(file_ + ": not a plan (expected a JSON object)");
  }

  [[nodiscard]] Json& plan() { return plan_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  const Json& member(const Json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key))
      throw InputError(file_ + ": " + where + " has no \"" + key + "\" (write it with `inertigrasp plan --json`)");
    return j[key];
  }
  std::string text(const Json& j, const std::string& key, const std::string& where) const {
    const Json& v = member(j, key, where);
    if (!v.is_string()) throw InputError(file_ + ": " + where + "." + key + " is not a string");
    return v.get<std::string>();
  }
  double number(const Json& j, const std::string& where) const {
    if (!j.is_number() || !std::isfinite(j.get<double>()))
      throw InputError(file_ + ": " + where + " is not a finite number");
    return j.get<double>();
  }
  Eigen::Vector3d vector3(const Json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) throw InputError(file_ + ": " + where + " is not a list of 3 numbers");
    return {number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]")};
  }
  Eigen::Isometry3d pose(const Json& rows, const std::string& where) const {
    if (!rows.is_array() || rows.size() != 4) throw InputError(file_ + ": " + where + " is not a 4x4 nested list");
    Eigen::Matrix4d m;
    for (std::size_t r = 0; r < 4; ++r) {
      if (!rows[r].is_array() || rows[r].size() != 4)
        throw InputError(file_ + ": " + where + " is not a 4x4 nested list");
      for (std::size_t c = 0; c < 4; ++c)
        m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
            number(rows[r][c], where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]");
    }
    if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 0.0))
      throw InputError(file_ + ": " + where + " has a last row other than [0, 0, 0, 1]");
    Eigen::Isometry3d X;
    X.matrix() = m;
    return X;
  }

  /// A file the plan names: as written when it exists from here, else
  /// beside the plan file.
  std::filesystem::path locate(const std::string& name, const std::string& what) const {
    const std::filesystem::path p(name);
    if (std::filesystem::exists(p)) return p;
    const std::filesystem::path beside = std::filesystem::path(file_).parent_path() / p;
    if (!p.is_absolute() && std::filesystem::exists(beside)) return beside;
    throw InputError(file_ + ": " + what + " '" + name + "' is not found (from here nor beside the plan)");
  }

 private:
  std::string file_;
  Json plan_;
};

/// A grasp as `plan --json` writes it; contacts take the gripper's contact
/// model and torsional_mu (the plan file records neither).
planner::Grasp read_grasp(const PlanReader& r, const Json& g, std::size_t index,
                          const planner::GripperDescription& gripper) {
  const std::string where = "grasps[" + std::to_string(index) + "]";
  planner::Grasp grasp;
  grasp.X_OG = r.pose(r.member(g, "X_OG", where), where + ".X_OG");
  const Json& contacts = r.member(g, "contacts", where);
  if (!contacts.is_array()) throw InputError(r.file() + ": " + where + ".contacts is not a list");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string at = where + ".contacts[" + std::to_string(i) + "]";
    wrench::Contact c;
    c.position = r.vector3(r.member(contacts[i], "position", at), at + ".position");
    c.normal = r.vector3(r.member(contacts[i], "normal", at), at + ".normal");
    c.mu = r.number(r.member(contacts[i], "mu", at), at + ".mu");
    c.model = gripper.contact_model;
    c.torsional_mu = gripper.torsional_mu;
    grasp.contacts.push_back(c);
    grasp.fingertip_centers.push_back(r.vector3(r.member(contacts[i], "fingertip_center", at), at + ".fingertip_center"));
  }
  return grasp;
}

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
Json settings_json(const simulation::Simulator& sim, const SimulateArgs& a, double seconds) {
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

void print_table(const std::vector<simulation::Trial>& trials, const simulation::Simulator& sim) {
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

int run_simulate(const SimulateArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  PlanReader reader(a.plan_file);
  Json& plan = reader.plan();
  const Json& object_json = reader.member(plan, "object", "the plan");
  const std::string object_file = reader.text(object_json, "file", "object");
  const double scale = reader.number(reader.member(object_json, "scale", "object"), "object.scale");
  if (!(scale > 0.0)) throw InputError(reader.file() + ": object.scale " + std::to_string(scale) + " (accepted: > 0)");
  const std::string gripper_name = a.gripper.empty() ? reader.text(plan, "gripper", "the plan") : a.gripper;
  planner::GripperDescription gripper;
  try {
    gripper = planner::gripper_by_name_or_file(gripper_name);
  } catch (const InputError& e) {
    throw InputError(reader.file() + ": " + e.what() + " (give its description with --gripper FILE)");
  }
  Json& grasps_json = plan["grasps"];
  if (!grasps_json.is_array()) throw InputError(reader.file() + ": \"grasps\" is missing or not a list");
  const std::size_t count = std::min(a.grasps.value_or(grasps_json.size()), grasps_json.size());
  std::vector<planner::Grasp> grasps;
  for (std::size_t i = 0; i < count; ++i) grasps.push_back(read_grasp(reader, grasps_json[i], i, gripper));

  geometry::GraspObjectOptions object_options;
  object_options.import.scale = scale;
  const auto object = geometry::GraspObject::load(reader.locate(object_file, "object file"), object_options);
  if (object_json.contains("facets") && object_json["facets"].is_number_unsigned() &&
      object_json["facets"].get<std::size_t>() != object->mesh().num_triangles())
    throw InputError(reader.file() + ": object file '" + object_file + "' now gives " +
                     std::to_string(object->mesh().num_triangles()) + " facets, the plan was made on " +
                     std::to_string(object_json["facets"].get<std::size_t>()) + " (the file changed since planning)");

  simulation::ObjectPhysicsOptions physics;
  physics.density = a.density;
  physics.mass = a.mass;
  physics.cache_directory = a.cache;
  simulation::SimulationOptions options;
  options.trajectory_every = a.trajectory_every;
  const simulation::Simulator simulator(simulation::PreparedObject::prepare(*object, physics), gripper, options);
  for (std::size_t i = 0; i < grasps.size(); ++i) try {
      simulator.check(grasps[i]);
    } catch (const InputError& e) {
      throw InputError(reader.file() + ": grasps[" + std::to_string(i) + "]: " + e.what());
    }
  const std::vector<simulation::Trial> trials = simulator.run(grasps, a.threads);
  for (std::size_t i = 0; i < trials.size(); ++i) grasps_json[i]["physics"] = to_json(trials[i]);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  plan["simulation"] = settings_json(simulator, a, seconds);

  const bool json_to_stdout = a.json_file == "-";
  if (!a.quiet && !json_to_stdout) print_table(trials, simulator);
  if (json_to_stdout) {
    std::cout << plan.dump(2) << '\n';
  } else if (!a.json_file.empty()) {
    std::ofstream out(a.json_file);
    if (!out) throw InputError(a.json_file + ": cannot write the JSON output");
    out << plan.dump(2) << '\n';
  }
  return 0;
}

}  // namespace

CommandRun add_simulate_command(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Execute a plan's grasps in MuJoCo (close, lift, shake)");
  cmd->add_option("PLAN", a->plan_file, "Plan JSON written by `inertigrasp plan --json`")->required();
  cmd->add_option("--grasps", a->grasps, "Simulate the first K grasps (default: all)")
      ->check(integer_between(0, 1'000'000));
  auto* density = cmd->add_option("--density", a->density, "Object density, kg/m^3 (default 1000)")
                      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--mass", a->mass, "Object mass, kg, instead of a density")
      ->check(finite_real(RealBound::Positive))
      ->excludes(density);
  cmd->add_option("--gripper", a->gripper, "Gripper name or JSON file (default: the plan's, by name)");
  cmd->add_option("--decomposition-cache", a->cache,
                  "Folder keeping each object's convex decomposition between runs");
  cmd->add_option("--threads", a->threads, "Threads (0: all)")->check(integer_between(0, 1024));
  cmd->add_option("--trajectory", a->trajectory_every,
                  "Record the object's pose in the hand every N steps (physics.trajectory; 0: none)")
      ->check(integer_between(0, 1'000'000));
  cmd->add_option("--json", a->json_file, "Write the plan with `physics` per grasp as JSON (- for stdout)");
  cmd->add_flag("--quiet", a->quiet, "Do not print the table");
  return [a] { return run_simulate(*a); };
}

}  // namespace inertigrasp::apps
