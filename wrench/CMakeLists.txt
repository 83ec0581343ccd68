# inertigrasp::wrench — contacts, friction cones, torque scale, primitive
# wrenches, the grasp matrix, and the wrench-space hulls shared by closure/
# and quality/ (qhull_r and CGAL's exact dD kernel, each in its own .cpp).
add_library(inertigrasp_wrench
  src/contact.cpp
  src/friction_cone.cpp
  src/torque_scale.cpp
  src/primitive_wrenches.cpp
  src/grasp_matrix.cpp
  # wrench hull
  src/wrench_hull_qhull.cpp
  src/wrench_hull_exact.cpp
)
add_library(inertigrasp::wrench ALIAS inertigrasp_wrench)
target_include_directories(inertigrasp_wrench PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_wrench
  PUBLIC inertigrasp::core Eigen3::Eigen
  # wrench hull libraries
  PRIVATE Qhull::qhull_r CGAL::CGAL CGAL::Eigen3_support
)
inertigrasp_warnings(inertigrasp_wrench)
