#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>

#include <array>
#include <cstddef>
#include <filesystem>
#include <numbers>

// The URDF files of robot/urdf/, as arrays (cmake/EmbedFile.cmake).
namespace inertigrasp::embedded {
extern const unsigned char robot_urdf_pa10[];
extern const std::size_t robot_urdf_pa10_size;
extern const unsigned char robot_urdf_pa10_7[];
extern const std::size_t robot_urdf_pa10_7_size;
extern const unsigned char robot_urdf_panda[];
extern const std::size_t robot_urdf_panda_size;
}  // namespace inertigrasp::embedded

namespace inertigrasp::robot {

namespace {

struct Builtin {
  const char* name;
  const unsigned char* urdf;
  const std::size_t* size;
};

const std::array<Builtin, 3>& builtins() {
  static const std::array<Builtin, 3> table{{
      {"pa10", embedded::robot_urdf_pa10, &embedded::robot_urdf_pa10_size},
      {"pa10-7", embedded::robot_urdf_pa10_7, &embedded::robot_urdf_pa10_7_size},
      {"panda", embedded::robot_urdf_panda, &embedded::robot_urdf_panda_size},
  }};
  return table;
}

const Builtin& find_builtin(const std::string& name) {
  for (const Builtin& builtin : builtins())
    if (name == builtin.name) return builtin;
  std::string names;
  for (const Builtin& builtin : builtins()) names += std::string(names.empty() ? "" : ", ") + builtin.name;
  throw InputError("robot '" + name + "': not a built-in robot (" + names + ")");
}

}  // namespace

std::vector<std::string> builtin_robot_names() {
  std::vector<std::string> names;
  for (const Builtin& builtin : builtins()) names.emplace_back(builtin.name);
  return names;
}

std::string default_robot_name() { return "pa10"; }

std::string_view builtin_robot_urdf(const std::string& name) {
  const Builtin& builtin = find_builtin(name);
  return {reinterpret_cast<const char*>(builtin.urdf), *builtin.size};
}

RobotModel builtin_robot(const std::string& name, const RobotLoadOptions& options) {
  RobotLoadOptions builtin_options = options;
  builtin_options.tool_link = "flange";
  builtin_options.mesh_directory.clear();
  return parse_robot_urdf(std::string(builtin_robot_urdf(name)), "builtin robot '" + name + "'", builtin_options);
}

Eigen::VectorXd builtin_robot_home(const std::string& name) {
  (void)find_builtin(name);
  constexpr double pi = std::numbers::pi;
  Eigen::VectorXd home;
  if (name == "pa10") {
    home.resize(6);
    home << 0.0, 0.0, pi / 2, 0.0, pi / 2, 0.0;
  } else if (name == "pa10-7") {
    home.resize(7);
    home << 0.0, 0.0, 0.0, pi / 2, 0.0, pi / 2, 0.0;
  } else {
    home.resize(7);
    home << 0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4;
  }
  return home;
}

RobotModel robot_by_name_or_file(const std::string& name_or_file, const RobotLoadOptions& options) {
  for (const Builtin& builtin : builtins())
    if (name_or_file == builtin.name) return builtin_robot(name_or_file, options);
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_file, error)) return load_robot(name_or_file, options);
  std::string names;
  for (const Builtin& builtin : builtins()) names += std::string(names.empty() ? "" : ", ") + builtin.name;
  throw InputError("robot '" + name_or_file + "': neither a built-in robot (" + names + ") nor a URDF file");
}

}  // namespace inertigrasp::robot
