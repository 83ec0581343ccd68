# Fuzz targets (docs/reliability.md). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput.
#  - Always: <name>_fuzz_replay = the target + replay_main.cpp, registered in
#    CTest to replay tests/fuzz/corpus/<name>/ and tests/fuzz/regressions/<name>/.
#  - With INERTIGRASP_FUZZ=ON (clang; cmake/InertigraspSanitizers.cmake):
#    <name>_fuzz, linked with libFuzzer (scripts/fuzz runs them).
function(inertigrasp_add_fuzz_target)
  cmake_parse_arguments(F "" "NAME" "LIBS" ${ARGN})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_NAME})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${F_NAME})

  add_executable(${F_NAME}_replay ${F_NAME}.cpp replay_main.cpp)
  target_link_libraries(${F_NAME}_replay PRIVATE ${F_LIBS})
  inertigrasp_warnings(${F_NAME}_replay)
  add_test(NAME ${F_NAME}_replay COMMAND ${F_NAME}_replay ${corpus} ${regressions})
  set_tests_properties(${F_NAME}_replay PROPERTIES TIMEOUT 600)

  if(INERTIGRASP_FUZZ)
    add_executable(${F_NAME} ${F_NAME}.cpp)
    target_link_libraries(${F_NAME} PRIVATE ${F_LIBS})
    # -static-libsan: libFuzzer needs the static ASan runtime (with the
    # shared one, cmake/InertigraspSanitizers.cmake, it aborts at startup
    # with "ASan runtime does not come first in initial library list").
    target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer -static-libsan)
    inertigrasp_warnings(${F_NAME})
  endif()
endfunction()

inertigrasp_add_fuzz_target(NAME mesh_pipeline_fuzz LIBS inertigrasp::geometry)
inertigrasp_add_fuzz_target(NAME closure_fuzz LIBS inertigrasp::closure inertigrasp::wrench)
inertigrasp_add_fuzz_target(NAME quality_fuzz LIBS inertigrasp::quality inertigrasp::wrench)
