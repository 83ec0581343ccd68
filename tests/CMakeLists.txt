# The test suites; inertigrasp_test_support comes from tests/support (the
# top-level CMakeLists.txt adds it, for the benchmarks too).
add_subdirectory(geometry)
add_subdirectory(wrench)
add_subdirectory(closure)
add_subdirectory(quality)
add_subdirectory(robot)
add_subdirectory(planner)
add_subdirectory(simulation)
if(TARGET inertigrasp)  # the CLI (INERTIGRASP_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(scripts)  # scripts/objects, which inspects with the CLI
endif()
add_subdirectory(bench)
add_subdirectory(reliability)
add_subdirectory(python)  # pytest suites of the Python bindings
add_subdirectory(fuzz)  # fuzz targets' replay tests (and libFuzzer builds with INERTIGRASP_FUZZ)
add_subdirectory(paper)  # plot/table scripts of the reproduction report (bench/plots)
add_subdirectory(package)  # cmake --install, then the README's example built against it
