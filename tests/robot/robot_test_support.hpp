// Shared helpers of the robot tests: random configurations drawn
// independently of the library's sampler, small URDF texts, load options
// that skip the allowed-collision sampling.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>
#include <inertigrasp/robot/urdf_loader.hpp>

#include <Eigen/Core>

#include <numbers>
#include <random>
#include <string>

namespace inertigrasp::robot::test {

inline Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& random) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const bool wraps = model.continuous()[static_cast<std::size_t>(i)];
    const double lo = wraps ? -std::numbers::pi : model.lower_limits()[i];
    const double hi = wraps ? std::numbers::pi : model.upper_limits()[i];
    q[i] = std::uniform_real_distribution<double>(lo, hi)(random);
  }
  return q;
}

inline RobotLoadOptions fast_load(const std::string& tool = {}) {
  RobotLoadOptions options;
  options.tool_link = tool;
  options.acm_samples = 0;
  return options;
}

/// Revolute (tilted axis), prismatic, continuous, a fixed joint and a
/// revolute with a rolled origin: base -> ... -> tip, 4 degrees of freedom.
inline std::string mixed_joint_urdf() {
  return R"(<robot name="mixed">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0.1 -0.2 0.3"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <link name="l1"/>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.05 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.1" effort="1" velocity="1"/>
  </joint>
  <link name="l2"/>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l3"/>
  <joint name="bracket" type="fixed">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.1" rpy="0 0.5 0"/>
  </joint>
  <link name="l4"/>
  <joint name="j4" type="revolute">
    <parent link="l4"/><child link="tip"/>
    <origin xyz="0.05 0.02 0.15" rpy="0.3 0.2 0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="tip"/>
</robot>)";
}

/// base -j1-> arm -j2-> hand -fixed-> tip, and hand -finger_joint (prismatic,
/// [0.01, 0.04])-> finger: two leaves.
inline std::string branched_urdf() {
  return R"(<robot name="branched">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="arm"/>
  <joint name="j2" type="revolute">
    <parent link="arm"/><child link="hand"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <link name="hand"/>
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/><child link="tip"/><origin xyz="0 0 0.1"/>
  </joint>
  <link name="tip"/>
  <joint name="finger_joint" type="prismatic">
    <parent link="hand"/><child link="finger"/>
    <origin xyz="0 0 0.05"/><axis xyz="1 0 0"/><limit lower="0.01" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <link name="finger"/>
</robot>)";
}

}  // namespace inertigrasp::robot::test
