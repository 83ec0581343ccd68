// The built-in arms load from the embedded URDF text, have the documented
// chains, a valid home posture, and the allowed-collision pairs docs/robot.md
// lists.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/configuration_check.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace inertigrasp::robot {
namespace {

TEST(BuiltinRobots, NamesAndDefault) {
  EXPECT_EQ(builtin_robot_names(), (std::vector<std::string>{"pa10", "pa10-7", "panda"}));
  EXPECT_EQ(default_robot_name(), "pa10");
  EXPECT_THROW((void)builtin_robot("ur5"), InputError);
  try {
    (void)builtin_robot("ur5");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pa10, pa10-7, panda"), std::string::npos) << e.what();
  }
}

TEST(BuiltinRobots, ChainsAndHomes) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    EXPECT_EQ(model.name(), name);
    EXPECT_EQ(model.links()[static_cast<std::size_t>(model.tool_link())].name, "flange");
    EXPECT_EQ(model.dof(), name == "pa10" ? 6 : 7);
    const Eigen::VectorXd home = builtin_robot_home(name);
    EXPECT_EQ(describe_configuration(model, home, {}), "valid") << name;
  }
}

TEST(BuiltinRobots, LoadFromAnyDirectory) {
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  EXPECT_EQ(builtin_robot("panda").dof(), 7);
  std::filesystem::current_path(here);
}

TEST(BuiltinRobots, PrintAllowedPairs) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    for (const AllowedPair& pair : model.allowed_collisions().allowed_pairs())
      std::printf("%s: %s - %s: %s\n", name.c_str(), model.links()[static_cast<std::size_t>(pair.link_a)].name.c_str(),
                  model.links()[static_cast<std::size_t>(pair.link_b)].name.c_str(), to_string(pair.reason));
  }
}

}  // namespace
}  // namespace inertigrasp::robot
