// `inertigrasp view RESULT.json --html OUT.html`: the browser page of a plan
// written by `inertigrasp plan --json` (plan_html.hpp). The object and the
// obstacles are read again from the files the JSON names (relative names
// from the current directory, else from the JSON's directory), the object
// scaled by the recorded object.scale and repaired as `plan` does. A
// grasp's physics.trajectory (`simulate --trajectory N`), which the page
// replays, is checked row by row.
#include "commands.hpp"
#include "plan_html.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

namespace inertigrasp::apps {
namespace {

struct ViewArgs {
  std::string json_file;
  std::string html_file;
};

/// j[key], which must be present with the given type; messages name the key.
const nlohmann::json& require(const nlohmann::json& j, const std::string& key, nlohmann::json::value_t type,
                              const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(where + ": no \"" + key + "\" (write it with a current `inertigrasp plan --json`)");
  const nlohmann::json& v = j[key];
  const bool number = type == nlohmann::json::value_t::number_float;
  if (number ? !v.is_number() : v.type() != type)
    throw InputError(where + ": \"" + key + "\" has the wrong type (" + v.type_name() + ")");
  return v;
}

Eigen::Isometry3d pose_from_rows(const nlohmann::json& rows, const std::string& where) {
  if (!rows.is_array() || rows.size() != 4) throw InputError(where + ": expected a 4x4 nested list");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const auto& row = rows[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4) throw InputError(where + ": expected a 4x4 nested list");
    for (int c = 0; c < 4; ++c) {
      const auto& x = row[static_cast<std::size_t>(c)];
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        throw InputError(where + ": entry (" + std::to_string(r) + "," + std::to_string(c) + ") is not a finite number");
      m(r, c) = x.get<double>();
    }
  }
  Eigen::Isometry3d X;
  X.matrix() = m;
  return X;
}

/// How far from 1 a trajectory quaternion's norm may be: `simulate` writes
/// unit quaternions to 17 digits, so more is an edited or foreign row.
constexpr double quaternion_norm_tolerance = 1e-6;

/// Row `where` of physics.trajectory: [t, x, y, z, qw, qx, qy, qz], finite,
/// t >= 0 and after `previous_time`, the quaternion unit. Returns t.
double check_trajectory_row(const nlohmann::json& row, double previous_time, const std::string& where) {
  if (!row.is_array() || row.size() != 8)
    throw InputError(where + ": expected 8 numbers [t, x, y, z, qw, qx, qy, qz]");
  std::array<double, 8> v{};
  for (std::size_t k = 0; k < 8; ++k) {
    if (!row[k].is_number() || !std::isfinite(row[k].get<double>()))
      throw InputError(where + ": entry " + std::to_string(k) + " is not a finite number");
    v[k] = row[k].get<double>();
  }
  if (v[0] < 0.0) throw InputError(where + ": time " + std::to_string(v[0]) + " is before the trial's start");
  if (!(v[0] > previous_time))
    throw InputError(where + ": time " + std::to_string(v[0]) + " is not after the previous row's " +
                     std::to_string(previous_time) + " (times must increase)");
  const double norm = std::hypot(std::hypot(v[4], v[5]), std::hypot(v[6], v[7]));
  if (std::abs(norm - 1.0) > quaternion_norm_tolerance)
    throw InputError(where + ": quaternion (qw, qx, qy, qz) has norm " + std::to_string(norm) +
                     " (accepted: within 1e-6 of 1)");
  return v[0];
}

/// A grasp's physics.trajectory, when it has one: a non-empty list of
/// valid rows (what the page replays).
void check_trajectory(const nlohmann::json& grasp, const std::string& where) {
  if (!grasp.contains("physics")) return;
  const nlohmann::json& physics = grasp["physics"];
  if (!physics.is_object()) throw InputError(where + ".physics: not an object");
  if (!physics.contains("trajectory")) return;
  const nlohmann::json& rows = physics["trajectory"];
  if (!rows.is_array() || rows.empty())
    throw InputError(where + ".physics.trajectory: expected a non-empty list of rows");
  double time = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < rows.size(); ++r)
    time = check_trajectory_row(rows[r], time, where + ".physics.trajectory[" + std::to_string(r) + "]");
}

/// A file the JSON names: as written when it exists from here, else next to
/// the JSON file.
std::filesystem::path locate(const std::string& name, const std::filesystem::path& json_file) {
  const std::filesystem::path p(name);
  if (p.is_absolute() || std::filesystem::exists(p)) return p;
  const std::filesystem::path beside = json_file.parent_path() / p;
  if (std::filesystem::exists(beside)) return beside;
  throw InputError(json_file.string() + ": the file it names, '" + name + "', is not found (from here nor beside it)");
}

int run_view(const ViewArgs& a) {
  require_viewer();
  std::ifstream in(a.json_file);
  if (!in) throw InputError(a.json_file + ": cannot read the plan JSON");
  nlohmann::json plan;
  try {
    plan = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(a.json_file + ": not valid JSON (" + e.what() + ")");
  }
  using T = nlohmann::json::value_t;
  const auto& object = require(plan, "object", T::object, a.json_file);
  const std::string file = require(object, "file", T::string, a.json_file + " object").get<std::string>();
  const double scale = require(object, "scale", T::number_float, a.json_file + " object").get<double>();
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InputError(a.json_file + ": object.scale " + std::to_string(scale) + " (accepted: a finite number > 0)");
  const auto& grasps = require(plan, "grasps", T::array, a.json_file);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const std::string where = a.json_file + " grasps[" + std::to_string(i) + "]";
    require(grasps[i], "gripper_body", T::object, where);
    require(grasps[i], "contacts", T::array, where);
    pose_from_rows(require(grasps[i], "X_OG", T::array, where), where + ".X_OG");
    check_trajectory(grasps[i], where);
  }
  require(plan, "conventions", T::object, a.json_file);
  const auto& environment = require(plan, "environment", T::object, a.json_file);

  geometry::GraspObjectOptions options;
  options.import.scale = scale;
  const auto loaded = geometry::GraspObject::load(locate(file, a.json_file), options);

  std::vector<ViewerObstacle> obstacles;
  const auto& list = require(environment, "obstacles", T::array, a.json_file + " environment");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = a.json_file + " environment.obstacles[" + std::to_string(i) + "]";
    ViewerObstacle o;
    o.name = require(list[i], "file", T::string, where).get<std::string>();
    o.X_OB = pose_from_rows(require(list[i], "X_OB", T::array, where), where + ".X_OB");
    o.mesh = geometry::import_mesh(locate(o.name, a.json_file));
    obstacles.push_back(std::move(o));
  }
  write_viewer_html(plan, loaded->mesh(), obstacles, a.html_file);
  return 0;
}

}  // namespace

CommandRun add_view_command(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Write a self-contained HTML viewer page of a plan JSON");
  cmd->add_option("RESULT", a->json_file, "Plan JSON written by `inertigrasp plan --json`")->required();
  cmd->add_option("--html", a->html_file, "The HTML page to write")->required();
  return [a] { return run_view(*a); };
}

}  // namespace inertigrasp::apps
