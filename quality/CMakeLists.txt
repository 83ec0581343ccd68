# inertigrasp::quality — grasp quality metrics behind one interface and one
# registry (quality_metric.hpp): Ferrari-Canny epsilon three ways, Q_inf, GWS
# volume, Borst's task wrench space, stability border, contact geometry and
# grasp-matrix measures, and the combined score.
add_library(inertigrasp_quality
  # epsilon
  src/epsilon_qhull.cpp
  src/epsilon_exact.cpp
  src/epsilon_fast.cpp
  # metrics
  src/quality_metric.cpp
  src/quality_registry.cpp
  src/ferrari_canny_metrics.cpp
  src/epsilon_linf.cpp
  src/gws_volume.cpp
  src/tws_ellipsoid.cpp
  src/stability_border.cpp
  src/cm_distance.cpp
  src/grasp_polygon.cpp
  src/grasp_polygon_area.cpp
  src/grasp_polygon_shape.cpp
  src/grasp_matrix_spectrum.cpp
  src/gm_min_singular_value.cpp
  src/gm_ellipsoid_volume.cpp
  src/gm_isotropy.cpp
  src/combined_score.cpp
  src/object_context.cpp
)
add_library(inertigrasp::quality ALIAS inertigrasp_quality)
target_include_directories(inertigrasp_quality PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# geometry PUBLIC: object_context.hpp builds the object-aware metrics' data
# from a GraspObject.
target_link_libraries(inertigrasp_quality PUBLIC inertigrasp::wrench inertigrasp::geometry)
inertigrasp_warnings(inertigrasp_quality)
