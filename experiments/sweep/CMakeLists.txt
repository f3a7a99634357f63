# vigil_sweep: config-driven sweeps (experiments/sweep): configs, job enumeration, the worker
# pool that writes runs.jsonl, resume, shards and merge.
add_library(vigil_sweep config.cpp jobs.cpp record.cpp runner.cpp runs_file.cpp)
target_include_directories(vigil_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vigil_sweep PRIVATE VIGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vigil_sweep PUBLIC vigil_pipeline vigil_record vigil_disturbance vigil_planners nlohmann_json::nlohmann_json)
