# vigil_planners: stage 4, sensor placement (ALGORITHMS.md §3, §5, §6.8). One folder per
# algorithm; planners/registry.cpp names them.
file(GLOB_RECURSE VIGIL_PLANNERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vigil_planners ${VIGIL_PLANNERS_SOURCES})
target_include_directories(vigil_planners PUBLIC ${PROJECT_SOURCE_DIR})
# planners/tour (the tour-aware planner) optimises the inspection tour itself, so the planners link
# the distance and TSP stages; only planners/tour may include distance/ or tsp/ (.ci/run).
target_link_libraries(vigil_planners PUBLIC vigil_geometry vigil_distance vigil_tsp nlohmann_json::nlohmann_json)
