# Google Benchmark programs and the comparison harness.
add_executable(mass_properties_bench mass_properties_bench.cpp)
target_link_libraries(mass_properties_bench PRIVATE inertigrasp::geometry inertigrasp_test_support benchmark::benchmark_main)
inertigrasp_warnings(mass_properties_bench)
add_executable(geometry_bench geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE inertigrasp::geometry inertigrasp_test_support benchmark::benchmark_main)
inertigrasp_warnings(geometry_bench)
add_executable(ray_scene_bench ray_scene_bench.cpp)
target_link_libraries(ray_scene_bench PRIVATE inertigrasp::geometry inertigrasp_test_support benchmark::benchmark_main)
inertigrasp_warnings(ray_scene_bench)
# Force-closure tests: throughput per test, and the agreement experiment.
add_executable(closure_bench closure_bench.cpp)
target_include_directories(closure_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/closure)
target_link_libraries(closure_bench PRIVATE inertigrasp::closure benchmark::benchmark)
inertigrasp_warnings(closure_bench)
add_executable(closure_agreement closure_agreement.cpp)
target_include_directories(closure_agreement PRIVATE ${PROJECT_SOURCE_DIR}/tests/closure)
target_link_libraries(closure_agreement PRIVATE inertigrasp::closure)
inertigrasp_warnings(closure_agreement)
# Ferrari-Canny Q1 three ways: per-grasp time, and the fast-vs-qhull agreement experiment.
add_executable(epsilon_bench epsilon_bench.cpp)
target_link_libraries(epsilon_bench PRIVATE inertigrasp::quality benchmark::benchmark)
inertigrasp_warnings(epsilon_bench)
add_executable(epsilon_agreement epsilon_agreement.cpp)
target_link_libraries(epsilon_agreement PRIVATE inertigrasp::quality)
inertigrasp_warnings(epsilon_agreement)
# Collision filter: FCL against Embree sphere covers and the hybrid (planner/collision.hpp).
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE inertigrasp::planner inertigrasp_test_support benchmark::benchmark)
inertigrasp_warnings(collision_bench)
# Import and repair (geometry/import.hpp, repair.hpp) on the shared meshes.
add_executable(import_repair_bench import_repair_bench.cpp)
target_link_libraries(import_repair_bench PRIVATE inertigrasp::geometry inertigrasp_test_support benchmark::benchmark TBB::tbb)
inertigrasp_warnings(import_repair_bench)
# Grasp generators: candidates per second per generator.
add_executable(generator_bench generator_bench.cpp)
target_link_libraries(generator_bench PRIVATE inertigrasp::planner inertigrasp_test_support benchmark::benchmark)
inertigrasp_warnings(generator_bench)
# Every quality metric: per-grasp time at 3 x 8 and as contacts and edges grow.
add_executable(metrics_bench metrics_bench.cpp)
target_include_directories(metrics_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/quality)
target_link_libraries(metrics_bench PRIVATE inertigrasp::quality benchmark::benchmark)
inertigrasp_warnings(metrics_bench)
# The planner end to end: Table I workload, time to the first grasp, candidates per second.
add_executable(plan_bench plan_bench.cpp)
target_compile_definitions(plan_bench PRIVATE INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}")
target_link_libraries(plan_bench PRIVATE inertigrasp::planner benchmark::benchmark)
inertigrasp_warnings(plan_bench)
# The comparison harness (docs/experiments.md): inertigrasp-bench runs an experiment config
# (bench/experiments/*.json) into an SQLite database created from
# bench/harness/schema.sql, compiled in below.
set(INERTIGRASP_CGAL_DATA "${CMAKE_BINARY_DIR}/cgal-data/data")
if(NOT EXISTS "${INERTIGRASP_CGAL_DATA}/meshes" AND EXISTS /usr/share/doc/libcgal-dev/data.tar.gz)
  # ${CGAL_DATA} of the configs: libcgal-demo's meshes, extracted once.
  file(ARCHIVE_EXTRACT INPUT /usr/share/doc/libcgal-dev/data.tar.gz
       DESTINATION "${CMAKE_BINARY_DIR}/cgal-data" PATTERNS "data/meshes/*")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS harness/schema.sql)
file(READ harness/schema.sql INERTIGRASP_SCHEMA_SQL)
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/harness_schema.cpp"
     CONTENT "// Generated from bench/harness/schema.sql by bench/CMakeLists.txt.\nnamespace inertigrasp::bench {\nextern const char* const kSchemaSql;\nconst char* const kSchemaSql = R\"sql(@INERTIGRASP_SCHEMA_SQL@)sql\";\n}\n"
     @ONLY)
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse HEAD
                OUTPUT_VARIABLE INERTIGRASP_CONFIGURE_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
add_library(inertigrasp_bench_harness STATIC
  harness/config.cpp
  harness/database.cpp
  harness/system_info.cpp
  harness/prepared_object.cpp
  harness/obstacles.cpp
  harness/runner.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/harness_schema.cpp")
target_include_directories(inertigrasp_bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_compile_definitions(inertigrasp_bench_harness PRIVATE
  INERTIGRASP_BENCH_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}"
  INERTIGRASP_BENCH_CGAL_DATA="${INERTIGRASP_CGAL_DATA}"
  INERTIGRASP_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  INERTIGRASP_BENCH_VERSION="${PROJECT_VERSION}"
  INERTIGRASP_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INERTIGRASP_BENCH_CONFIGURE_COMMIT="${INERTIGRASP_CONFIGURE_COMMIT}")
target_link_libraries(inertigrasp_bench_harness
  PUBLIC inertigrasp::planner nlohmann_json::nlohmann_json
  PRIVATE inertigrasp::simulation SQLite::SQLite3 TBB::tbb)
inertigrasp_warnings(inertigrasp_bench_harness)
# The closure stress set into the same database (docs/experiments.md).
add_executable(closure_stress closure_stress/main.cpp closure_stress/stress_families.cpp)
target_include_directories(closure_stress PRIVATE ${PROJECT_SOURCE_DIR}/tests/closure)
target_link_libraries(closure_stress PRIVATE inertigrasp_bench_harness inertigrasp::closure CLI11::CLI11)
inertigrasp_warnings(closure_stress)
add_executable(inertigrasp-bench harness/main.cpp)
target_link_libraries(inertigrasp-bench PRIVATE inertigrasp_bench_harness CLI11::CLI11)
inertigrasp_warnings(inertigrasp-bench)
# What the planner's candidate log costs (off, on, on with grasps).
add_executable(candidate_log_bench harness/candidate_log_bench.cpp)
target_compile_definitions(candidate_log_bench PRIVATE INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}")
target_link_libraries(candidate_log_bench PRIVATE inertigrasp::planner benchmark::benchmark)
inertigrasp_warnings(candidate_log_bench)
# The robot module: IK solves per second, success and errors per solver and
# arm; what FK, self-collision checks and a joint-space plan cost.
add_executable(ik_bench ik_bench.cpp)
target_link_libraries(ik_bench PRIVATE inertigrasp::robot benchmark::benchmark)
inertigrasp_warnings(ik_bench)
# Simulated grasp trials per second, scene compilation, convex decomposition (simulation/).
add_executable(simulation_bench simulation_bench.cpp)
target_compile_definitions(simulation_bench PRIVATE INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}")
target_link_libraries(simulation_bench PRIVATE inertigrasp::simulation benchmark::benchmark)
inertigrasp_warnings(simulation_bench)

# The resolution sweep (issue 18): the elephant of CGAL's demo data and its
# flat subdivisions, generated in the benchmark.
add_executable(resolution_bench resolution_bench.cpp)
target_compile_definitions(resolution_bench PRIVATE INERTIGRASP_CGAL_DATA="${INERTIGRASP_CGAL_DATA}")
target_include_directories(resolution_bench PRIVATE ${PROJECT_SOURCE_DIR}/geometry/src)
target_link_libraries(resolution_bench PRIVATE inertigrasp::planner benchmark::benchmark TBB::tbb embree)
inertigrasp_warnings(resolution_bench)

# Quality under uncertainty: 100 samples per grasp (planner/robust_quality.hpp).
add_executable(robust_quality_bench robust_quality_bench.cpp)
target_compile_definitions(robust_quality_bench PRIVATE INERTIGRASP_SHARED_MESHES="${INERTIGRASP_SHARED_MESHES}"
                                                        INERTIGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(robust_quality_bench PRIVATE inertigrasp::planner benchmark::benchmark)
inertigrasp_warnings(robust_quality_bench)
