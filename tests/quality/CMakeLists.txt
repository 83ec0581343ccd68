# Tests of inertigrasp::quality.
inertigrasp_add_test(NAME quality_conformance_test SOURCES quality_conformance_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME epsilon_test SOURCES epsilon_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME epsilon_linf_test SOURCES epsilon_linf_test.cpp LIBS inertigrasp::quality)
