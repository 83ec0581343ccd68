# End-to-end tests of the inertigrasp tool, driven by Debian's Python.
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)
add_test(NAME inspect_cli_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/inspect_cli_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(inspect_cli_test PROPERTIES TIMEOUT 300)
add_test(NAME evaluate_cli_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_cli_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(evaluate_cli_test PROPERTIES TIMEOUT 600)
add_test(NAME plan_cli_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(plan_cli_test PROPERTIES TIMEOUT 600)
