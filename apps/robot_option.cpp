// The robot options (robot_option.hpp).
#include "robot_option.hpp"

#include "cli_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>

#include <algorithm>
#include <sstream>
#include <vector>

namespace inertigrasp::apps {
namespace {

std::vector<double> numbers(const std::string& text, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw InputError(std::string(option) + " " + text + ": '" + item + "' is not a finite number");
    values.push_back(value);
  }
  return values;
}

// The arm's reach from its base, along -x_O of the object.
constexpr double kDefaultBaseDistance = 0.45;

}  // namespace

void add_robot_options(CLI::App& cmd, RobotArgs& a) {
  cmd.add_option("--robot", a.robot,
                 "Arm that must execute the grasps: pa10 | pa10-7 | panda | a URDF file (IK, arm collision, path)");
  cmd.add_option("--robot-base", a.base,
                 "Robot base pose in the object frame: x,y,z[,qw,qx,qy,qz] (default: on the table 0.45 m along -x "
                 "from the centre of mass)");
  cmd.add_option("--home", a.home, "Home configuration q1,...,qn the paths start from (radians / metres)");
  cmd.add_option("--pregrasp-distance", a.pregrasp_distance, "Metres from the grasp back to the pre-grasp along +Z_G")
      ->check(finite_real(RealBound::NonNegative));
  cmd.add_option("--robot-time-budget", a.time_budget, "Seconds of path planning per grasp")
      ->check(finite_real(RealBound::Positive));
}

std::optional<planner::RobotSetup> robot_setup_for(const RobotArgs& a, const geometry::GraspObject& object,
                                                   std::optional<double> table_height) {
  if (a.robot.empty()) {
    if (!a.base.empty() || !a.home.empty()) throw InputError("--robot-base and --home need --robot");
    return std::nullopt;
  }
  planner::RobotSetup setup(robot::robot_by_name_or_file(a.robot));
  const std::vector<std::string> builtins = robot::builtin_robot_names();
  const bool builtin = std::find(builtins.begin(), builtins.end(), a.robot) != builtins.end();
  if (!a.home.empty()) {
    const std::vector<double> q = numbers(a.home, "--home");
    if (static_cast<int>(q.size()) != setup.model.dof())
      throw InputError("--home " + a.home + ": " + std::to_string(q.size()) + " values for the " +
                       std::to_string(setup.model.dof()) + " joints of '" + setup.model.name() + "'");
    setup.home = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  } else if (builtin) {
    setup.home = robot::builtin_robot_home(a.robot);
  } else {
    setup.home = 0.5 * (setup.model.lower_limits() + setup.model.upper_limits());
    for (Eigen::Index i = 0; i < setup.home.size(); ++i)
      if (!std::isfinite(setup.home[i])) setup.home[i] = 0.0;  // continuous joints
  }
  if (!a.base.empty()) {
    const std::vector<double> v = numbers(a.base, "--robot-base");
    if (v.size() != 3 && v.size() != 7)
      throw InputError("--robot-base " + a.base + ": expected x,y,z or x,y,z,qw,qx,qy,qz");
    setup.X_OB = Eigen::Isometry3d::Identity();
    setup.X_OB.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    if (v.size() == 7) {
      const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      if (!(std::abs(q.norm() - 1.0) < 1e-6))
        throw InputError("--robot-base " + a.base + ": the quaternion is not of unit length");
      setup.X_OB.linear() = q.normalized().toRotationMatrix();
    }
  } else {
    const Eigen::Vector3d cm = object.mass().center_of_mass;
    setup.X_OB = Eigen::Isometry3d::Identity();
    setup.X_OB.translation() =
        Eigen::Vector3d(cm.x() - kDefaultBaseDistance, cm.y(), table_height.value_or(object.bounds().min.z()));
  }
  setup.pregrasp_distance = a.pregrasp_distance;
  setup.execution.transfer.time_budget = a.time_budget;
  return setup;
}

}  // namespace inertigrasp::apps
