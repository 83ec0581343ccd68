# The install test (tests/package/CMakeLists.txt), in script mode:
#   1. cmake --install BUILD_DIR into WORK_DIR/prefix, made afresh;
#   2. no installed header includes a heavy dependency;
#   3. the first ```cpp block of README.md, configured and built as
#      downstream/ against that prefix with find_package(inertigrasp);
#   4. the program run on MESH: exit 0 and a best grasp printed.
foreach(var BUILD_DIR WORK_DIR README DOWNSTREAM MESH GENERATOR CXX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

# run(<what> <command>...): the command's output in `run_output`; a failure
# stops the test with the output.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(downstream_build "${WORK_DIR}/downstream")
# Afresh each time: a file left by an earlier run must not hide a missing
# install rule. (Compiles still hit ccache: the paths stay the same.)
file(REMOVE_RECURSE "${prefix}" "${downstream_build}")

run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

file(GLOB_RECURSE headers "${prefix}/include/*.hpp")
if(NOT headers)
  message(FATAL_ERROR "${prefix}/include: no headers installed")
endif()
foreach(header IN LISTS headers)
  file(STRINGS "${header}" heavy REGEX
       "#include *[<\"](CGAL/|embree3/|libqhull_r/|qhull|glpk\\.h|assimp/|mujoco/|ompl/|kdl/|urdf|fcl/|nlopt)")
  if(heavy)
    message(FATAL_ERROR "${header}: an installed header includes a private dependency: ${heavy}")
  endif()
endforeach()

file(READ "${README}" readme)
string(FIND "${readme}" "```cpp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "${README}: no ```cpp block (its first one is the example this test builds)")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme}" ${begin} -1 rest)
string(FIND "${rest}" "\n```" end)
if(end EQUAL -1)
  message(FATAL_ERROR "${README}: the first ```cpp block is not closed")
endif()
string(SUBSTRING "${rest}" 0 ${end} example)
file(WRITE "${WORK_DIR}/readme_example.cpp" "${example}\n")

# Empty values (no launcher, no sanitizer flags) leave CMake's defaults.
set(configure "${CMAKE_COMMAND}" -S "${DOWNSTREAM}" -B "${downstream_build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}"
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}"
    "-DEXAMPLE_SOURCE=${WORK_DIR}/readme_example.cpp")
run("configuring the downstream project" ${configure})
run("building the README's example" "${CMAKE_COMMAND}" --build "${downstream_build}")

run("the README's example on ${MESH}" "${downstream_build}/readme_example" "${MESH}")
message(STATUS "readme_example ${MESH}:\n${run_output}")
if(NOT run_output MATCHES "force-closure grasps of [0-9]+ candidates" OR NOT run_output MATCHES "X_OG")
  message(FATAL_ERROR "the README's example printed no best grasp")
endif()
