# The Python package `inertigrasp`: the compiled extension inertigrasp._core
# (pybind11 from Debian, one binding file per library module) and the
# pure-Python files, laid out in <build>/python/inertigrasp/ so that putting
# <build>/python on sys.path (scripts/setup writes a .pth file for that)
# imports it. Built for /usr/bin/python3 (-DPython_EXECUTABLE).
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(INERTIGRASP_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "Folder to put on sys.path")

pybind11_add_module(inertigrasp_python MODULE
  src/module.cpp
  src/conversions.cpp
  src/geometry.cpp
  src/wrench.cpp
  src/closure.cpp
  src/quality.cpp
  src/planner.cpp
  src/simulation.cpp
)
set_target_properties(inertigrasp_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/inertigrasp)
target_link_libraries(inertigrasp_python PRIVATE
  inertigrasp::geometry inertigrasp::wrench inertigrasp::closure inertigrasp::quality inertigrasp::planner
  inertigrasp::simulation)
inertigrasp_warnings(inertigrasp_python)

# The pure-Python half, copied next to the extension (re-copied when edited).
set(INERTIGRASP_PYTHON_SOURCES __init__.py progress.py)
foreach(file ${INERTIGRASP_PYTHON_SOURCES})
  configure_file(inertigrasp/${file} ${CMAKE_CURRENT_BINARY_DIR}/inertigrasp/${file} COPYONLY)
endforeach()
