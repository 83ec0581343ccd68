# inertigrasp_warnings(target): the warning set every project target compiles with.
function(inertigrasp_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# inertigrasp_add_test(NAME name SOURCES a.cpp ... LIBS lib ...)
# One GoogleTest executable, its cases registered with CTest one by one.
function(inertigrasp_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} inertigrasp_test_support GTest::gtest_main)
  inertigrasp_warnings(${T_NAME})
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
