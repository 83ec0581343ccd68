# Test support: where the shared third-party meshes live, and helpers to skip
# cleanly when they are absent.
add_library(inertigrasp_test_support INTERFACE)
target_include_directories(inertigrasp_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(inertigrasp_test_support INTERFACE
  INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}")
target_link_libraries(inertigrasp_test_support INTERFACE GTest::gtest)

add_subdirectory(geometry)
add_subdirectory(wrench)
add_subdirectory(closure)
add_subdirectory(quality)
add_subdirectory(robot)
add_subdirectory(planner)
add_subdirectory(simulation)
add_subdirectory(apps)
add_subdirectory(bench)
add_subdirectory(reliability)
add_subdirectory(python)  # pytest suites of the Python bindings
add_subdirectory(fuzz)  # fuzz targets' replay tests (and libFuzzer builds with INERTIGRASP_FUZZ)
add_subdirectory(paper)  # plot/table scripts of the reproduction report (bench/plots)
