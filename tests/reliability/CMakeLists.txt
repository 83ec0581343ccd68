# Reliability tests (docs/reliability.md): the hostile-mesh corpus through the CLI, option
# and API validation, determinism and thread safety.
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)

# The corpus and the option checks run the CLI (INERTIGRASP_BUILD_APPS).
if(TARGET inertigrasp)
  # The corpus runs one subprocess per file; shards let CTest spread it over
  # the cores (each shard extracts or writes its own files under the build tree).
  set(corpus_work ${CMAKE_CURRENT_BINARY_DIR}/hostile_corpus)
  foreach(shard IN ITEMS "shared;0/2" "shared;1/2" "cgal;0/4" "cgal;1/4" "cgal;2/4" "cgal;3/4" "generated;0/1")
    list(GET shard 0 source)
    list(GET shard 1 part)
    string(REPLACE "/" "_of_" part_name ${part})
    set(name hostile_corpus_${source}_${part_name})
    add_test(NAME ${name}
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_corpus_test.py $<TARGET_FILE:inertigrasp>
                     --source ${source} --shard ${part} --workdir ${corpus_work}
                     --shared-meshes ${INERTIGRASP_SHARED_MESHES})
    math(EXPR corpus_timeout "600 * ${INERTIGRASP_TEST_TIMEOUT_SCALE}")  # x5 in sanitizer builds
    set_tests_properties(${name} PROPERTIES TIMEOUT ${corpus_timeout} SKIP_RETURN_CODE 77)
  endforeach()

  # Every bad option of inspect, evaluate and plan: exit 2, one line naming it.
  add_test(NAME cli_validation_test
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_validation_test.py $<TARGET_FILE:inertigrasp>)
  set_tests_properties(cli_validation_test PROPERTIES TIMEOUT 600)
endif()

# Same seed, same plan: threads, runs, concurrent callers (run under TSan by
# the sanitizer build).
inertigrasp_add_test(NAME determinism_test SOURCES determinism_test.cpp LIBS inertigrasp::planner)

# Every public entry point refuses bad values with an InputError saying what
# is accepted; a table per module.
inertigrasp_add_test(NAME input_validation_test SOURCES input_validation_test.cpp LIBS inertigrasp::planner)
