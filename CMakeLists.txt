# inertigrasp: a grasp planner based on inertial properties, and the
# force-closure tests and quality metrics around it.
cmake_minimum_required(VERSION 3.25)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL warns loudly without a build type, and the benchmarks mean nothing in Debug.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

project(inertigrasp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The libraries always build; each option below can be OFF on its own
# (docs/package.md).
option(INERTIGRASP_BUILD_TESTS "Build the test suites (GoogleTest, pytest, CLI tests)" ON)
option(INERTIGRASP_BUILD_BENCH "Build the Google Benchmark programs and the experiment harness" ON)
option(INERTIGRASP_BUILD_APPS "Build the inertigrasp command-line tool" ON)
option(INERTIGRASP_BUILD_VIEWER "Bundle the browser viewer into the tool (needs Node.js and npm)" ON)
option(INERTIGRASP_BUILD_PYTHON "Build the Python bindings (pybind11)" ON)
set(INERTIGRASP_SHARED_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/meshes"
    CACHE PATH "Folder of third-party test meshes (tests skip when absent)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(InertigraspDependencies)
include(InertigraspHelpers)
include(InertigraspSanitizers)  # ASan/UBSan, TSan, libFuzzer builds (off by default)

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(wrench)
add_subdirectory(closure)
add_subdirectory(quality)
add_subdirectory(robot)
add_subdirectory(planner)
add_subdirectory(simulation)  # executes the planner's grasps in MuJoCo
if(INERTIGRASP_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(INERTIGRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(InertigraspInstall)  # install(), the exported targets, the package config, CPack

# The benchmarks use the tests' mesh helpers (tests/support), not GoogleTest's runner.
if(INERTIGRASP_BUILD_TESTS OR INERTIGRASP_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(INERTIGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INERTIGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
