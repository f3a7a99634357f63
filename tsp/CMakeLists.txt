# vigil_tsp: stage 6, chained Lin-Kernighan and bounds. Depends on nothing of ours but common/,
# and never on CGAL (checked in .ci/run).
file(GLOB_RECURSE VIGIL_TSP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vigil_tsp ${VIGIL_TSP_SOURCES})
target_include_directories(vigil_tsp PUBLIC ${PROJECT_SOURCE_DIR})
