# Tests of inertigrasp::planner.
# generators
inertigrasp_add_test(NAME fingertip_placement_test SOURCES fingertip_placement_test.cpp LIBS inertigrasp::planner)
