# Tests of inertigrasp::closure.
inertigrasp_add_test(NAME closure_conformance_test SOURCES conformance_test.cpp LIBS inertigrasp::closure)
