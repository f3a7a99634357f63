# One GoogleTest executable per tests/<stage>_*_test.cpp file. Tests that need ../shared read
# VIGIL_SHARED_DIR and skip with a printed reason when it does not exist.
set(VIGIL_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared data (maps, tsplib, paper)")
include(GoogleTest)
file(GLOB VIGIL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${VIGIL_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vigil_pipeline vigil_geometry vigil_planners vigil_distance vigil_tsp nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VIGIL_EXE="$<TARGET_FILE:vigil>"
                                             VIGIL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(name MATCHES "^experiments_(sweep|disturbance)")  # experiments/sweep, experiments/disturbance
    target_link_libraries(${name} PRIVATE vigil_sweep)
  endif()
  if(name MATCHES "^experiments_tables")  # experiments/tables (runs.jsonl -> tables)
    target_link_libraries(${name} PRIVATE vigil_tables)
  endif()
  if(name MATCHES "^fuzz_")  # tests/fuzz: the fuzz targets' entry points, replayed on stored inputs
    target_link_libraries(${name} PRIVATE vigil_fuzz_entries)
  endif()
  if(name MATCHES "^cli_")  # only the end-to-end tests run the vigil executable
    add_dependencies(${name} vigil)
  endif()
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "VIGIL_SHARED_DIR=${VIGIL_SHARED_DIR}" TIMEOUT 300
                       DISCOVERY_TIMEOUT 60)
endforeach()
