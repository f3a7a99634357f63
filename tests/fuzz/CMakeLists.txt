# The parse-and-validate entry points of the fuzz targets (entry_points.hpp). Each libFuzzer
# executable compiles its own entry file and links only the stage it needs (VIGIL_BUILD_FUZZERS,
# scripts/fuzz); vigil_fuzz_entries has them all for tests/fuzz_regression_test.cpp, which replays
# tests/data/fuzz/<target>/* in the normal suite. cli/guard_file.cpp is compiled in because cli/
# is an executable, not a library.
set(VIGIL_FUZZ_GUARD_SOURCES entry_guards.cpp ${PROJECT_SOURCE_DIR}/cli/guard_file.cpp)
add_library(vigil_fuzz_entries STATIC entry_points.cpp entry_map.cpp entry_tsplib.cpp entry_config.cpp
                                      ${VIGIL_FUZZ_GUARD_SOURCES})
target_include_directories(vigil_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_fuzz_entries PUBLIC vigil_sweep vigil_pipeline vigil_geometry vigil_planners vigil_tsp
                                                nlohmann_json::nlohmann_json)

if(VIGIL_BUILD_FUZZERS)
  add_executable(fuzz_map fuzz_map.cpp entry_map.cpp)
  target_link_libraries(fuzz_map PRIVATE vigil_geometry)
  add_executable(fuzz_tsplib fuzz_tsplib.cpp entry_tsplib.cpp)
  target_link_libraries(fuzz_tsplib PRIVATE vigil_tsp)
  add_executable(fuzz_config fuzz_config.cpp entry_config.cpp)
  target_link_libraries(fuzz_config PRIVATE vigil_sweep)
  add_executable(fuzz_guards fuzz_guards.cpp ${VIGIL_FUZZ_GUARD_SOURCES})
  target_link_libraries(fuzz_guards PRIVATE vigil_pipeline vigil_planners nlohmann_json::nlohmann_json)
  foreach(target map tsplib config guards)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()
