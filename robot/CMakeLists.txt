# inertigrasp::robot — robot arms: URDF descriptions (urdfdom), the built-in
# arms (urdf/*.urdf, compiled in), forward and inverse kinematics (analytic,
# Levenberg-Marquardt, KDL), self-collision (FCL), joint-space planning
# (OMPL) and straight tool motions. Environment collision comes from the
# caller as a callback (configuration_check.hpp).

# KDL and OMPL export no CMake target: inertigrasp_kdl and inertigrasp_ompl
# wrap what their configs set (cmake/InertigraspImportedTargets.cmake).

# The built-in arms' URDF files as C++ arrays (cmake/EmbedFile.cmake).
set(robot_embedded)
foreach(asset IN ITEMS "robot_urdf_pa10|pa10.urdf" "robot_urdf_pa10_7|pa10_7.urdf" "robot_urdf_panda|panda.urdf")
  string(REPLACE "|" ";" asset "${asset}")
  list(GET asset 0 symbol)
  list(GET asset 1 file)
  set(input "${CMAKE_CURRENT_SOURCE_DIR}/urdf/${file}")
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp"
    COMMAND "${CMAKE_COMMAND}" "-DINPUT=${input}" "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp"
            "-DSYMBOL=${symbol}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
    DEPENDS "${input}" "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
    COMMENT "embedding robot/urdf/${file}"
    VERBATIM)
  list(APPEND robot_embedded "${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp")
endforeach()

add_library(inertigrasp_robot
  # model
  src/robot_model.cpp
  src/model_builder.cpp
  src/urdf_loader.cpp
  src/builtin_robots.cpp
  ${robot_embedded}
  src/sampling.cpp
  # kinematics
  src/kinematics.cpp
  # inverse kinematics
  src/ik_common.cpp
  src/ik_lm.cpp
  src/ik_analytic.cpp
  src/ik_kdl.cpp
  src/ik_registry.cpp
  # collision
  src/collision_shapes.cpp
  src/fcl_geometry.cpp
  src/self_collision.cpp
  src/allowed_collisions.cpp
  src/configuration_check.cpp
  # motion
  src/motion_planner.cpp
  src/straight_line.cpp
  src/grasp_execution.cpp
)
add_library(inertigrasp::robot ALIAS inertigrasp_robot)
target_include_directories(inertigrasp_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_robot
  PUBLIC inertigrasp::geometry Eigen3::Eigen
  PRIVATE fcl urdfdom::urdfdom_model console_bridge::console_bridge inertigrasp_kdl inertigrasp_ompl
)
inertigrasp_warnings(inertigrasp_robot)
