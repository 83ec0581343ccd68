# inertigrasp::closure — interchangeable force-closure tests behind one
# interface and one registry (docs/design.md). Each test lives in its own .cpp; the
# solver libraries stay PRIVATE so that no public header pulls them in.
#
# The CGAL translation units are an object library of their own so that
# CGAL's -frounding-math reaches only them, not the floating-point tests.
add_library(inertigrasp_closure_cgal OBJECT
  src/lp_exact_cgal.cpp
  src/exact_rank_cgal.cpp
)
target_include_directories(inertigrasp_closure_cgal PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(inertigrasp_closure_cgal PRIVATE inertigrasp::wrench CGAL::CGAL)
inertigrasp_warnings(inertigrasp_closure_cgal)

add_library(inertigrasp_closure
  src/force_closure.cpp
  src/screening.cpp
  src/planar_closure.cpp
  src/li_geometric.cpp
  src/nguyen_antipodal.cpp
  src/lp_margin_glpk.cpp
  src/hull_containment.cpp
)
add_library(inertigrasp::closure ALIAS inertigrasp_closure)
target_include_directories(inertigrasp_closure PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The CGAL objects join as sources, not as a linked target, so that the
# installed export (cmake/InertigraspInstall.cmake) needs no internal target.
target_sources(inertigrasp_closure PRIVATE $<TARGET_OBJECTS:inertigrasp_closure_cgal>)
target_link_libraries(inertigrasp_closure
  PUBLIC inertigrasp::wrench
  PRIVATE $<LINK_ONLY:CGAL::CGAL> GLPK::glpk)
inertigrasp_warnings(inertigrasp_closure)
