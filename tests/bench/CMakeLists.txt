# Tests of the benchmark harness (bench/harness/) and the planner's candidate
# log it records.
inertigrasp_add_test(NAME candidate_log_test SOURCES candidate_log_test.cpp LIBS inertigrasp::planner)
if(INERTIGRASP_BUILD_BENCH)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)
  add_test(NAME harness_test
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/harness_test.py $<TARGET_FILE:inertigrasp-bench>
                   ${PROJECT_SOURCE_DIR}/bench/experiments/tiny.json ${INERTIGRASP_SHARED_MESHES})
  set_tests_properties(harness_test PROPERTIES TIMEOUT 600)
  inertigrasp_add_test(NAME random_boxes_test SOURCES random_boxes_test.cpp LIBS inertigrasp_bench_harness)
  add_test(NAME closure_stress_test
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/closure_stress_test.py $<TARGET_FILE:closure_stress>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(closure_stress_test PROPERTIES TIMEOUT 300)
endif()
