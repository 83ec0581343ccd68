# Tests of inertigrasp::planner.
# gripper
inertigrasp_add_test(NAME gripper_test SOURCES gripper_test.cpp LIBS inertigrasp::planner)
target_compile_definitions(gripper_test PRIVATE INERTIGRASP_GRIPPERS_DIR="${PROJECT_SOURCE_DIR}/planner/grippers")
inertigrasp_add_test(NAME collision_test SOURCES collision_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME reachability_test SOURCES reachability_test.cpp LIBS inertigrasp::planner)
# generators
inertigrasp_add_test(NAME fingertip_placement_test SOURCES fingertip_placement_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME inertia_generator_test SOURCES inertia_generator_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME inertia_ablation_test SOURCES inertia_ablation_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME random_generators_test SOURCES random_generators_test.cpp LIBS inertigrasp::planner)
# pipeline
inertigrasp_add_test(NAME refinement_test SOURCES refinement_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME robust_quality_test SOURCES robust_quality_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME plan_test SOURCES plan_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME plan_reuse_test SOURCES plan_reuse_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME resolution_invariance_test SOURCES resolution_invariance_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME early_rejection_test SOURCES early_rejection_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME generator_options_json_test SOURCES generator_options_json_test.cpp LIBS inertigrasp::planner)
inertigrasp_add_test(NAME robot_in_the_loop_test SOURCES robot_in_the_loop_test.cpp LIBS inertigrasp::planner)
