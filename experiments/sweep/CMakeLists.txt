# vigil_sweep: config-driven sweeps (experiments/sweep): configs, job enumeration, the worker
# pool that writes runs.jsonl, resume, shards and merge.
add_library(vigil_sweep config.cpp jobs.cpp record.cpp runner.cpp runs_file.cpp)
target_include_directories(vigil_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vigil_sweep PRIVATE VIGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vigil_sweep PUBLIC vigil_pipeline vigil_record vigil_disturbance vigil_planners nlohmann_json::nlohmann_json)

# The commit this binary is built from, for manifest.json (the checkout may move on after the build).
set(VIGIL_BUILD_COMMIT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(vigil_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${VIGIL_BUILD_COMMIT_DIR}/build_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${VIGIL_BUILD_COMMIT_DIR}/build_commit.hpp
  VERBATIM)
add_dependencies(vigil_sweep vigil_build_commit)
target_include_directories(vigil_sweep PRIVATE ${VIGIL_BUILD_COMMIT_DIR})
