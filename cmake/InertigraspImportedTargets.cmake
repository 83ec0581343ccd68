# Targets for the dependencies that ship no CMake target, after their
# find_package (cmake/InertigraspDependencies.cmake in the build; the
# installed inertigraspConfig.cmake for a downstream project, whose link of
# the static libraries needs them: $<LINK_ONLY:...> in inertigraspTargets.cmake).
# Each is created once, so that including this file twice is harmless.

# GLPK ships neither a CMake config nor a pkg-config file.
if(NOT TARGET GLPK::glpk)
  find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
  find_library(GLPK_LIBRARY glpk REQUIRED)
  add_library(GLPK::glpk UNKNOWN IMPORTED)
  set_target_properties(GLPK::glpk PROPERTIES
    IMPORTED_LOCATION "${GLPK_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")
endif()

# Bullet's HACD convex decomposition (Debian: libbullet-extras-dev): no config.
if(NOT TARGET HACD::HACD)
  find_path(HACD_INCLUDE_DIR hacdHACD.h PATH_SUFFIXES bullet/HACD REQUIRED)
  find_library(HACD_LIBRARY HACD REQUIRED)
  add_library(HACD::HACD UNKNOWN IMPORTED)
  set_target_properties(HACD::HACD PROPERTIES
    IMPORTED_LOCATION "${HACD_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${HACD_INCLUDE_DIR}")
endif()

# KDL and OMPL have configs that set variables, not targets (the robot
# module, tests/robot and the benchmarks link these).
if(NOT TARGET inertigrasp_kdl)
  add_library(inertigrasp_kdl INTERFACE IMPORTED)
  set_target_properties(inertigrasp_kdl PROPERTIES INTERFACE_LINK_LIBRARIES "${orocos_kdl_LIBRARIES}")
endif()
if(NOT TARGET inertigrasp_ompl)
  add_library(inertigrasp_ompl INTERFACE IMPORTED)
  set_target_properties(inertigrasp_ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}" INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
