# The package as another project sees it (install_test.cmake): this build
# installed into a scratch prefix, then the README's first ```cpp block built
# against it with find_package(inertigrasp) and run on a box mesh, so that
# neither the install rules nor the README's example can drift.
#
# The downstream compile gets this build's compiler, launcher (ccache) and
# sanitizer flags: an instrumented static library needs them at its link.
get_property(package_compile_options DIRECTORY PROPERTY COMPILE_OPTIONS)
get_property(package_link_options DIRECTORY PROPERTY LINK_OPTIONS)
list(JOIN package_compile_options " " package_cxx_flags)
list(JOIN package_link_options " " package_link_flags)
add_test(NAME package_install_test
         COMMAND ${CMAKE_COMMAND}
                 "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
                 "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
                 "-DDOWNSTREAM=${CMAKE_CURRENT_SOURCE_DIR}/downstream"
                 "-DMESH=${PROJECT_SOURCE_DIR}/bench/experiments/meshes/box_4x6x8cm.off"
                 "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
                 "-DCXX=${CMAKE_CXX_COMPILER}"
                 "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 "-DCXX_FLAGS=${package_cxx_flags}"
                 "-DLINK_FLAGS=${package_link_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
math(EXPR package_timeout "300 * ${INERTIGRASP_TEST_TIMEOUT_SCALE}")  # x5 in sanitizer builds
set_tests_properties(package_install_test PROPERTIES TIMEOUT ${package_timeout})
