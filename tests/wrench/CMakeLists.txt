# Tests of inertigrasp::wrench.
inertigrasp_add_test(NAME friction_cone_test SOURCES friction_cone_test.cpp LIBS inertigrasp::wrench)
inertigrasp_add_test(NAME primitive_wrenches_test SOURCES primitive_wrenches_test.cpp LIBS inertigrasp::wrench)
inertigrasp_add_test(NAME torque_scale_test SOURCES torque_scale_test.cpp LIBS inertigrasp::wrench)
inertigrasp_add_test(NAME wrench_hull_test SOURCES wrench_hull_test.cpp LIBS inertigrasp::wrench)
