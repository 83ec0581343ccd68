# pytest suites of the Python bindings (python/), one CTest entry per file so
# that ctest --parallel runs them side by side. They import the package from
# the build tree (PYTHONPATH) and compare with the CLI ($INERTIGRASP_CLI).
if(NOT TARGET inertigrasp_python OR NOT TARGET inertigrasp)
  return()  # configured with -DINERTIGRASP_BUILD_PYTHON=OFF or -DINERTIGRASP_BUILD_APPS=OFF
endif()
set(INERTIGRASP_PYTEST_FILES test_api.py test_geometry.py test_closure_quality.py test_plan.py)
foreach(file ${INERTIGRASP_PYTEST_FILES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${INERTIGRASP_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;INERTIGRASP_CLI=$<TARGET_FILE:inertigrasp>;INERTIGRASP_SHARED_MESHES_DEFAULT=${INERTIGRASP_SHARED_MESHES}")
endforeach()
