# inertigrasp::core — what every module shares and nothing heavy: the error
# types (error.hpp), the registry lookup helpers (registry.hpp) and the
# TriangleMesh with its elementary measures (triangle_mesh.hpp). Eigen only,
# so that wrench and closure users do not link geometry's CGAL, Embree and
# assimp. The names keep their namespaces (inertigrasp::InputError,
# inertigrasp::geometry::TriangleMesh): the target follows the dependency,
# the namespace follows the concept.
add_library(inertigrasp_core
  src/triangle_mesh.cpp
)
add_library(inertigrasp::core ALIAS inertigrasp_core)
target_include_directories(inertigrasp_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inertigrasp_core PUBLIC Eigen3::Eigen)
# The modules' public headers are C++20 (std::span, <numbers>): every user
# compiles them as such, the installed targets' users too.
target_compile_features(inertigrasp_core PUBLIC cxx_std_20)
inertigrasp_warnings(inertigrasp_core)
