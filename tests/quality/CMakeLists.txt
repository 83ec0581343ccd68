# Tests of inertigrasp::quality.
inertigrasp_add_test(NAME epsilon_test SOURCES epsilon_test.cpp LIBS inertigrasp::quality)
