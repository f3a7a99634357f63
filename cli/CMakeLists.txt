# The `vigil` command-line tool.
file(GLOB VIGIL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vigil ${VIGIL_CLI_SOURCES})
target_compile_definitions(vigil PRIVATE VIGIL_VERSION="${PROJECT_VERSION}")
target_link_libraries(vigil PRIVATE vigil_sweep vigil_trend vigil_report vigil_tables vigil_draw vigil_pipeline vigil_geometry vigil_planners vigil_distance vigil_tsp Boost::program_options nlohmann_json::nlohmann_json)
# build/vigil, so that the README's and the scripts' paths are short and stable.
set_target_properties(vigil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
