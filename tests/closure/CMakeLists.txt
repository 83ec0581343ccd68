# Tests of inertigrasp::closure.
inertigrasp_add_test(NAME closure_conformance_test SOURCES conformance_test.cpp LIBS inertigrasp::closure)
inertigrasp_add_test(NAME closure_planar_test SOURCES planar_closure_test.cpp LIBS inertigrasp::closure)
inertigrasp_add_test(NAME closure_differential_test SOURCES differential_test.cpp LIBS inertigrasp::closure inertigrasp::geometry)
inertigrasp_add_test(NAME closure_thread_safety_test SOURCES thread_safety_test.cpp LIBS inertigrasp::closure Threads::Threads)
