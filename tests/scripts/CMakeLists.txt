# The project's scripts (scripts/): scripts/objects' extraction, manifest and
# scale rule on a fake Sweet Home 3D library written by the test, checked
# with the CLI's inspect (the real 127 MB sweethome3d-furniture is not needed).
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)
add_test(NAME scripts_objects_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/objects_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:inertigrasp>)
set_tests_properties(scripts_objects_test PROPERTIES TIMEOUT 300)
