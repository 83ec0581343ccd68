# Tests of inertigrasp::robot.
# kdl_parser (the ROS maintainers' URDF -> KDL reader) is an independent
# check of our URDF reading; its catkin-style config pulls in ROS packages,
# so only its library and header are looked up.
find_library(INERTIGRASP_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(INERTIGRASP_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
add_library(inertigrasp_kdl_parser UNKNOWN IMPORTED)
set_target_properties(inertigrasp_kdl_parser PROPERTIES
  IMPORTED_LOCATION "${INERTIGRASP_KDL_PARSER_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${INERTIGRASP_KDL_PARSER_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "inertigrasp_kdl;urdfdom::urdfdom_model")

# model
inertigrasp_add_test(NAME urdf_loader_test SOURCES urdf_loader_test.cpp LIBS inertigrasp::robot console_bridge::console_bridge)
inertigrasp_add_test(NAME builtin_robots_test SOURCES builtin_robots_test.cpp LIBS inertigrasp::robot)
# kinematics
inertigrasp_add_test(NAME kinematics_test SOURCES kinematics_test.cpp LIBS inertigrasp::robot inertigrasp_kdl_parser)
inertigrasp_add_test(NAME inverse_kinematics_test SOURCES inverse_kinematics_test.cpp LIBS inertigrasp::robot)
# collision
inertigrasp_add_test(NAME self_collision_test SOURCES self_collision_test.cpp LIBS inertigrasp::robot)
# motion
inertigrasp_add_test(NAME motion_planner_test SOURCES motion_planner_test.cpp LIBS inertigrasp::robot)
inertigrasp_add_test(NAME straight_line_test SOURCES straight_line_test.cpp LIBS inertigrasp::robot)
inertigrasp_add_test(NAME grasp_execution_test SOURCES grasp_execution_test.cpp LIBS inertigrasp::robot)
