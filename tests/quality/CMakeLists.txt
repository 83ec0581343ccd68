# Tests of inertigrasp::quality.
inertigrasp_add_test(NAME quality_conformance_test SOURCES quality_conformance_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME epsilon_test SOURCES epsilon_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME epsilon_linf_test SOURCES epsilon_linf_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME grasp_matrix_measures_test SOURCES grasp_matrix_measures_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME contact_geometry_test SOURCES contact_geometry_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME gws_volume_test SOURCES gws_volume_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME tws_ellipsoid_test SOURCES tws_ellipsoid_test.cpp LIBS inertigrasp::quality)
inertigrasp_add_test(NAME combined_score_test SOURCES combined_score_test.cpp LIBS inertigrasp::quality)
