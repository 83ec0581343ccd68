# inertigrasp::simulation — planned grasps executed in MuJoCo: the object's
# convex decomposition (HACD) and its Hausdorff distance, the gripper body as
# MuJoCo bodies, the close / lift / shake protocol and its trial records.
# It sits above the planner (it executes the planner's grasps). No public
# header includes MuJoCo or HACD.
add_library(inertigrasp_simulation
  # the object
  src/convex_decomposition_hacd.cpp
  src/hausdorff.cpp
  src/decomposition_cache.cpp
  src/prepared_object.cpp
  # options and the protocol's trajectory
  src/simulation_options.cpp
  src/protocol.cpp
  # the MuJoCo scene and a trial on it
  src/mujoco_support.cpp
  src/hand_layout.cpp
  src/scene_xml.cpp
  src/model_ids.cpp
  src/trial_setup.cpp
  src/contact_pruning.cpp
  src/trial_runner.cpp
  src/simulator.cpp
)
add_library(inertigrasp::simulation ALIAS inertigrasp_simulation)
target_include_directories(inertigrasp_simulation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_simulation
  PUBLIC inertigrasp::planner
  PRIVATE mujoco::mujoco HACD::HACD TBB::tbb
)
inertigrasp_warnings(inertigrasp_simulation)
