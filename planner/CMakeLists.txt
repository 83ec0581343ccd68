# inertigrasp::planner — grippers, grasp generators (the seed paper's
# inertia-guided one and the random baselines), reachability and collision
# filters, NLopt refinement and the plan() pipeline.
add_library(inertigrasp_planner
  # gripper
  src/gripper_kind.cpp
  src/gripper_description.cpp
  src/gripper_json.cpp
  src/gripper_body.cpp
  src/environment.cpp
  src/reachability.cpp
  # collision
  src/collision_world.cpp
  src/collision_fcl.cpp
  src/collision_embree.cpp
  # generators
  src/generator_registry.cpp
  src/generator_options_json.cpp
  src/fingertip_placement.cpp
  src/inertia_generator.cpp
  src/borst_random_generator.cpp
  src/surface_random_generator.cpp
  # pipeline
  src/plan.cpp
  src/plan_prepared.cpp
  src/candidate_evaluator.cpp
  src/robot_filter.cpp
  src/refinement.cpp
  src/robust_quality.cpp
)
add_library(inertigrasp::planner ALIAS inertigrasp_planner)
target_include_directories(inertigrasp_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_planner
  PUBLIC inertigrasp::geometry inertigrasp::wrench inertigrasp::closure inertigrasp::quality inertigrasp::robot
  PRIVATE fcl NLopt::nlopt TBB::tbb nlohmann_json::nlohmann_json
  # planner libraries
)
inertigrasp_warnings(inertigrasp_planner)
