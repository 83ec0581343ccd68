# inertigrasp::geometry — mesh import, repair, mass properties, ray and
# closest-point queries, feature edges, and the GraspObject bundle.
# Each CGAL facility sits in its own translation unit (15-40 s, up to 1.5 GB
# each to compile); no public header includes CGAL, Embree or assimp.
add_library(inertigrasp_geometry
  # mass properties
  src/mass_properties.cpp
  src/mass_mirtich.cpp
  src/mass_tetrahedra.cpp
  src/principal_frame.cpp
  # import: the library's readers (double precision), assimp for the rest
  src/import.cpp
  src/import_off.cpp
  src/import_obj.cpp
  src/import_ply.cpp
  src/import_stl.cpp
  src/import_polygons.cpp
  src/import_assimp.cpp
  src/import_header_check.cpp
  # repair
  src/repair_mesh.cpp
  src/repair_soup.cpp
  src/repair_diagnostics.cpp
  src/repair_pmp.cpp
  src/repair_holes.cpp
  src/repair_self_intersections.cpp
  src/repair_alpha_wrap.cpp
  src/repair_solid_agreement.cpp
  # queries
  src/embree_support.cpp
  src/ray_scene_embree.cpp
  src/patch_tree.cpp
  src/closest_points_embree.cpp
  src/aabb_reference_cgal.cpp
  # features
  src/feature_edges.cpp
  src/facet_regions.cpp
  src/feature_distance_embree.cpp
  src/feature_distance.cpp
  # grasp object
  src/grasp_object.cpp
  # resolution changes (simplify.hpp)
  src/simplify_edge_collapse.cpp
  src/subdivide_loop.cpp
  src/subdivide_midpoint.cpp
)
add_library(inertigrasp::geometry ALIAS inertigrasp_geometry)
target_include_directories(inertigrasp_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_geometry
  PUBLIC inertigrasp::core Eigen3::Eigen
  PRIVATE assimp::assimp embree TBB::tbb CGAL::CGAL Threads::Threads)
inertigrasp_warnings(inertigrasp_geometry)
