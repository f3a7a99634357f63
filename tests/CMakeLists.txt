# One GoogleTest executable per tests/<stage>_*_test.cpp file. Tests that need ../shared read
# VIGIL_SHARED_DIR and skip with a printed reason when it does not exist; tests that run the
# vigil executable fail when it is missing.
set(VIGIL_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared data (maps, tsplib, paper)")
include(GoogleTest)
file(GLOB VIGIL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${VIGIL_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vigil_pipeline vigil_geometry vigil_planners vigil_distance vigil_tsp nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VIGIL_EXE="$<TARGET_FILE:vigil>"
                                             VIGIL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(name MATCHES "^experiments_(sweep|disturbance|external)")  # experiments/sweep, disturbance, external
    target_link_libraries(${name} PRIVATE vigil_sweep)
  endif()
  if(name MATCHES "^experiments_external")  # experiments/external (child processes, external planners)
    target_link_libraries(${name} PRIVATE vigil_external)
  endif()
  if(name MATCHES "^experiments_tables")  # experiments/tables (runs.jsonl -> tables)
    target_link_libraries(${name} PRIVATE vigil_tables)
  endif()
  if(name MATCHES "^experiments_trend")  # experiments/trend (the benchmark history and its rule)
    target_link_libraries(${name} PRIVATE vigil_trend)
  endif()
  if(name MATCHES "^experiments_report")  # experiments/report (tables -> the HTML page)
    target_link_libraries(${name} PRIVATE vigil_report)
  endif()
  set(labels "")
  if(name MATCHES "^report_browser")  # headless Chromium (Debian chromium) and zlib for its PNG reader
    find_package(ZLIB REQUIRED)
    target_link_libraries(${name} PRIVATE ZLIB::ZLIB)
    set(labels LABELS browser)
  endif()
  if(name MATCHES "^fuzz_")  # tests/fuzz: the fuzz targets' entry points, replayed on stored inputs
    target_link_libraries(${name} PRIVATE vigil_fuzz_entries)
  endif()
  # Every test file that runs the vigil executable (run_vigil / VIGIL_EXE) depends on it, so that
  # building the test builds the binary; such tests fail, never skip, when it is missing.
  file(READ ${source} test_text)
  string(FIND "${test_text}" "run_vigil(" runs_vigil)
  string(FIND "${test_text}" "VIGIL_EXE" names_exe)
  if(runs_vigil GREATER -1 OR names_exe GREATER -1)
    add_dependencies(${name} vigil)
  endif()
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "VIGIL_SHARED_DIR=${VIGIL_SHARED_DIR}" TIMEOUT 300 ${labels}
                       DISCOVERY_TIMEOUT 60)
endforeach()

# The sweep on real cluster engines (issue 11 item 5): a one-node Slurm cluster (scripts/slurm-local,
# needs root and the Debian packages slurm-wlm and munge) and GNU Parallel, each running
# configs/smoke.json as 4 shards with one killed mid-run and resumed. They fail, never skip, when the
# packages or the daemons are missing (.ci/run installs them). ctest -L slurm / -L parallel.
foreach(engine slurm parallel)
  add_test(NAME sweep_engine_${engine}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/sweep-engine-test ${engine} $<TARGET_FILE:vigil>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep-engine-${engine})
  set_tests_properties(sweep_engine_${engine} PROPERTIES LABELS ${engine} TIMEOUT 300)
endforeach()

# scripts/tsp-vs-linkern --table --intervals on made-up CSVs with answers known by construction
# (the measuring half needs a linkern binary, which the repository does not hold).
add_test(NAME scripts_tsp_vs_linkern_table COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tsp-vs-linkern-table-test)
set_tests_properties(scripts_tsp_vs_linkern_table PROPERTIES TIMEOUT 120)
# Its measuring half against a stand-in linkern: at --time-limit T linkern gets T minus its own start.
add_test(NAME scripts_tsp_vs_linkern_budget
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tsp-vs-linkern-budget-test $<TARGET_FILE:vigil>)
set_tests_properties(scripts_tsp_vs_linkern_budget PROPERTIES TIMEOUT 120)
# scripts/tsp-ab, bound and search: one build against itself, and against stand-ins whose bound or
# tour differs.
add_test(NAME scripts_tsp_ab COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tsp-ab-test $<TARGET_FILE:vigil>)
set_tests_properties(scripts_tsp_ab PROPERTIES TIMEOUT 120)
# The instance names both take (uN, cN, uN-S, cN-S, TSPLIB first) against the generators run directly.
add_test(NAME scripts_tsp_instances COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tsp-instances-test)
set_tests_properties(scripts_tsp_instances PROPERTIES TIMEOUT 120)
# Paired length ratios with bootstrap intervals, against hand-computed ratios on small CSVs.
add_test(NAME scripts_tsp_paired COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tsp-paired-test)
set_tests_properties(scripts_tsp_paired PROPERTIES TIMEOUT 120)
