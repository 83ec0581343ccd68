# Test support: where the shared third-party meshes live, helpers to skip
# cleanly when they are absent (GoogleTest's GTEST_SKIP), and analytic
# meshes. The tests and the benchmarks both use it, so it is added whenever
# either is built.
add_library(inertigrasp_test_support INTERFACE)
target_include_directories(inertigrasp_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(inertigrasp_test_support INTERFACE
  INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}")
target_link_libraries(inertigrasp_test_support INTERFACE GTest::gtest)
