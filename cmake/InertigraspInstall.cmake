# install(): every library with its public headers, exported as the
# inertigrasp:: targets, and a package config, so that after
#   cmake --install build --prefix P
# a downstream project does find_package(inertigrasp) with P on
# CMAKE_PREFIX_PATH and links inertigrasp::planner (docs/package.md;
# tests/package builds the README's example that way).
#
# The libraries stay static: the tests, benchmarks and sanitizer builds keep
# the code they measure today. Their private dependencies reach the export
# as $<LINK_ONLY:...>, so a downstream link needs those packages too, and
# the config finds them (find_dependency) -- the Debian -dev packages the
# build needed. No compile flag or header of theirs reaches the downstream
# compile: the public headers include Eigen and the standard library only.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(INERTIGRASP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/inertigrasp")
set(INERTIGRASP_MODULES core geometry wrench closure quality robot planner simulation)

set(inertigrasp_library_targets)
foreach(module IN LISTS INERTIGRASP_MODULES)
  # inertigrasp_planner is inertigrasp::planner outside, as its ALIAS inside.
  set_target_properties(inertigrasp_${module} PROPERTIES EXPORT_NAME ${module})
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${module}/include/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  list(APPEND inertigrasp_library_targets inertigrasp_${module})
endforeach()
install(TARGETS ${inertigrasp_library_targets}
        EXPORT inertigraspTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(TARGET inertigrasp)
  install(TARGETS inertigrasp RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

install(EXPORT inertigraspTargets
        NAMESPACE inertigrasp::
        DESTINATION "${INERTIGRASP_INSTALL_CMAKEDIR}")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/inertigraspConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/inertigraspConfig.cmake"
  INSTALL_DESTINATION "${INERTIGRASP_INSTALL_CMAKEDIR}")
# 0.x: a minor version may change the API.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/inertigraspConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/inertigraspConfig.cmake"
  "${PROJECT_BINARY_DIR}/inertigraspConfigVersion.cmake"
  "${CMAKE_CURRENT_LIST_DIR}/InertigraspImportedTargets.cmake"
  DESTINATION "${INERTIGRASP_INSTALL_CMAKEDIR}")

# `cpack -G DEB` in the build folder: the installed tree as one .deb. The
# libraries are static, so it needs the -dev packages scripts/setup installs;
# the tool's shared libraries are found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME inertigrasp)
set(CPACK_PACKAGE_CONTACT "inertigrasp maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Grasp planning from inertial properties: C++ libraries and CLI")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
