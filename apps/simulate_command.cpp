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
#include "grasp_physics.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace inertigrasp::apps {
namespace {

struct SimulateArgs {
  std::string plan_file;
  std::optional<std::size_t> grasps;
  PhysicsArgs physics;
  std::string gripper;
  std::string json_file;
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

  // The density or mass of the plan file (plan --density/--mass), unless
  // given here.
  PhysicsArgs physics = a.physics;
  if (!physics.density && !physics.mass && plan.contains("physics_object")) {
    const Json& recorded = plan["physics_object"];
    const std::string where = "physics_object";
    if (recorded.contains("mass") && !recorded["mass"].is_null())
      physics.mass = reader.number(recorded["mass"], where + ".mass");
    else if (recorded.contains("density") && !recorded["density"].is_null())
      physics.density = reader.number(recorded["density"], where + ".density");
    if (!(physics.mass.value_or(1.0) > 0.0) || !(physics.density.value_or(1.0) > 0.0))
      throw InputError(reader.file() + ": physics_object has a density or mass <= 0");
  }
  const bool json_to_stdout = a.json_file == "-";
  add_physics(plan, *object, gripper, grasps, physics, a.quiet || json_to_stdout, reader.file(), start);
  plan["physics_object"] = physics_object_json(physics);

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
  auto* density = cmd->add_option("--density", a->physics.density, "Object density, kg/m^3 (default 1000)")
                      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--mass", a->physics.mass, "Object mass, kg, instead of a density")
      ->check(finite_real(RealBound::Positive))
      ->excludes(density);
  cmd->add_option("--gripper", a->gripper, "Gripper name or JSON file (default: the plan's, by name)");
  cmd->add_option("--decomposition-cache", a->physics.cache,
                  "Folder keeping each object's convex decomposition between runs");
  cmd->add_option("--threads", a->physics.threads, "Threads (0: all)")->check(integer_between(0, 1024));
  cmd->add_option("--trajectory", a->physics.trajectory_every,
                  "Record the object's pose in the hand every N steps (physics.trajectory; 0: none)")
      ->check(integer_between(0, 1'000'000));
  cmd->add_option("--json", a->json_file, "Write the plan with `physics` per grasp as JSON (- for stdout)");
  cmd->add_flag("--quiet", a->quiet, "Do not print the table");
  return [a] { return run_simulate(*a); };
}

}  // namespace inertigrasp::apps
