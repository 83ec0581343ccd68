# Every third-party dependency, found once, from Debian 12's packages
# (scripts/setup installs them). Targets are linked PRIVATE by the modules so
# that CGAL's -frounding-math and the heavy headers do not spread.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
if(INERTIGRASP_BUILD_APPS OR INERTIGRASP_BUILD_BENCH)
  find_package(CLI11 REQUIRED)  # the inertigrasp and inertigrasp-bench command lines
endif()
if(INERTIGRASP_BUILD_TESTS OR INERTIGRASP_BUILD_BENCH)
  find_package(GTest REQUIRED)  # tests/support's helpers, which the benchmarks use too
endif()
if(INERTIGRASP_BUILD_TESTS)
  include(GoogleTest)
endif()
if(INERTIGRASP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Wrench-space hulls and linear programs (closure/, quality/).
find_package(Qhull 8 REQUIRED)  # Qhull::qhull_r, the reentrant C API
include(CGAL_Eigen3_support)    # CGAL::Eigen3_support, for the dD kernels
# GLPK: InertigraspImportedTargets.cmake, below.

# The planner: collision checking (FCL 0.7), local refinement (NLopt).
find_package(fcl 0.7 REQUIRED)       # target fcl
find_package(NLopt 2.7 REQUIRED)     # NLopt::nlopt

# The robot arm (robot/CMakeLists.txt wraps KDL and OMPL, which export no target).
find_package(urdfdom REQUIRED)         # urdfdom::urdfdom_model; its errors go through console_bridge
find_package(console_bridge REQUIRED)  # console_bridge::console_bridge
find_package(orocos_kdl 1.5 REQUIRED)  # orocos_kdl_LIBRARIES
find_package(ompl 1.5 REQUIRED)        # OMPL_INCLUDE_DIRS, OMPL_LIBRARIES

if(INERTIGRASP_BUILD_APPS)
  # The PNG encoder of `inertigrasp plan --png` (apps/png_writer.cpp).
  find_package(ZLIB REQUIRED)          # ZLIB::ZLIB
  # The grasp files of `inertigrasp batch` (apps/hdf5_file.cpp): HDF5's C API.
  find_package(HDF5 REQUIRED COMPONENTS C)  # HDF5::HDF5 (Debian: libhdf5-dev, serial)
endif()

if(INERTIGRASP_BUILD_BENCH)
  # The results database of the benchmark harness (bench/harness/).
  find_package(SQLite3 REQUIRED)     # SQLite::SQLite3
endif()

# Physics simulation of planned grasps (simulation/): MuJoCo 2.2's C API
# (Debian: libmujoco-dev) and Bullet's HACD convex decomposition (Debian:
# libbullet-extras-dev), which ships no CMake config.
find_package(mujoco 2.2 REQUIRED)  # mujoco::mujoco

# Targets for the libraries that export none (GLPK, HACD, KDL, OMPL), in a
# file of their own that the installed package config includes too.
include(InertigraspImportedTargets)
