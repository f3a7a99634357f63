# vigil_pipeline: one job from map to tour (experiments/pipeline), shared by the CLI commands
# place, tour and plan and by the sweep runner.
add_library(vigil_pipeline pipeline.cpp solution.cpp)
target_include_directories(vigil_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vigil_pipeline PRIVATE VIGIL_VERSION="${PROJECT_VERSION}")
target_link_libraries(vigil_pipeline PUBLIC vigil_external vigil_planners vigil_distance vigil_geometry vigil_tsp nlohmann_json::nlohmann_json)
