# vigil_external: external planners (planners/EXTERNAL.md): a command that reads protocol 1 on
# its standard input and answers guards, run as a child process (child_process.*, no shell).
add_library(vigil_external child_process.cpp external_planner.cpp)
target_include_directories(vigil_external PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_external PUBLIC vigil_planners vigil_geometry nlohmann_json::nlohmann_json)
