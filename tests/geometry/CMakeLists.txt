# Tests of inertigrasp::geometry, one executable per source file under test.
inertigrasp_add_test(NAME triangle_mesh_test SOURCES triangle_mesh_test.cpp LIBS inertigrasp::geometry)
