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
# The HTML viewer in headless Chromium (Debian's), driven by playwright-core
# from the viewer's build-tree npm packages (apps/viewer); skipped (77) when
# /usr/bin/chromium is absent. Screenshots land in viewer_test_output/.
if(INERTIGRASP_VIEWER_NODE_MODULES)  # unset when the tool was built without the viewer
  add_test(NAME viewer_test
           COMMAND ${INERTIGRASP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.js $<TARGET_FILE:inertigrasp>
                   ${INERTIGRASP_VIEWER_NODE_MODULES} ${CMAKE_CURRENT_BINARY_DIR}/viewer_test_output)
  set_tests_properties(viewer_test PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
# `inertigrasp batch`: one process vs shards vs JSON lines byte-identical,
# HDF5 layout and values against plan/inspect, interrupt + resume, broken
# meshes, bad options (h5py from python3-h5py).
add_test(NAME batch_cli_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_cli_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(batch_cli_test PROPERTIES TIMEOUT 300)
# The Dask driver python/batch/dask_batch.py on a LocalCluster of 2 workers
# (python3-distributed): byte-identical to the single-process batch.
add_test(NAME batch_dask_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_dask_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(batch_dask_test PROPERTIES TIMEOUT 600)
# `inertigrasp simulate`: physics on a planned box, stable keys, the same
# physics twice, one-line errors for bad plan files.
add_test(NAME simulate_cli_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli_test.py $<TARGET_FILE:inertigrasp>)
set_tests_properties(simulate_cli_test PROPERTIES TIMEOUT 300)
