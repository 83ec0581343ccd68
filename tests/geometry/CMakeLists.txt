# Tests of inertigrasp::geometry, one executable per source file under test.
inertigrasp_add_test(NAME triangle_mesh_test SOURCES triangle_mesh_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME ray_scene_test SOURCES ray_scene_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME mass_properties_test SOURCES mass_properties_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME principal_frame_test SOURCES principal_frame_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME import_test SOURCES import_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME import_precision_test SOURCES import_precision_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME repair_test SOURCES repair_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME grasp_object_test SOURCES grasp_object_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME features_test SOURCES features_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME simplify_test SOURCES simplify_test.cpp LIBS inertigrasp::geometry)
# Reaches into repair's private stages (geometry/src/repair_internal.hpp) for
# the differential test of the self-intersection count.
# Reaches into the ray scene's private closest-point searches
# (geometry/src/patch_tree.hpp, closest_points_embree.hpp).
inertigrasp_add_test(NAME patch_tree_test SOURCES patch_tree_test.cpp LIBS inertigrasp::geometry)
inertigrasp_add_test(NAME self_intersections_test SOURCES self_intersections_test.cpp LIBS inertigrasp::geometry)
# The self-intersection broad phase (geometry/src/box_overlap_pairs.hpp).
inertigrasp_add_test(NAME box_overlap_pairs_test SOURCES box_overlap_pairs_test.cpp LIBS inertigrasp::geometry)
