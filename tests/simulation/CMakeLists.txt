# Tests of inertigrasp::simulation.
inertigrasp_add_test(NAME protocol_test SOURCES protocol_test.cpp LIBS inertigrasp::simulation)
inertigrasp_add_test(NAME convex_decomposition_test SOURCES convex_decomposition_test.cpp LIBS inertigrasp::simulation)
inertigrasp_add_test(NAME simulator_test SOURCES simulator_test.cpp LIBS inertigrasp::simulation)
