# A project outside inertigrasp, as a user writes one: the installed package
# found by find_package, one program (tests/package/install_test.cmake passes
# the README's example as EXAMPLE_SOURCE and the prefix on CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.25)
project(inertigrasp_downstream LANGUAGES CXX)

if(NOT EXAMPLE_SOURCE)
  message(FATAL_ERROR "-DEXAMPLE_SOURCE=file.cpp is required")
endif()
find_package(inertigrasp 0.1 REQUIRED)
add_executable(readme_example "${EXAMPLE_SOURCE}")
target_link_libraries(readme_example PRIVATE inertigrasp::planner)
