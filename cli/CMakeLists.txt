# The `vigil` command-line tool.
file(GLOB VIGIL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vigil ${VIGIL_CLI_SOURCES})
target_compile_definitions(vigil PRIVATE VIGIL_VERSION="${PROJECT_VERSION}")
target_link_libraries(vigil PRIVATE vigil_geometry vigil_tsp Boost::program_options nlohmann_json::nlohmann_json)
