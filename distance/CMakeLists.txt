# vigil_distance: stage 5, shortest paths in W between guards (ALGORITHMS.md §7 steps 1-2):
# exact segment-in-W walk, reflex-vertex roadmap, Boost.Graph Dijkstra, guard distance matrix.
file(GLOB_RECURSE VIGIL_DISTANCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vigil_distance ${VIGIL_DISTANCE_SOURCES})
target_include_directories(vigil_distance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_distance PUBLIC vigil_geometry vigil_tsp Boost::graph)

# experiments/bench links every bm_*.cpp against geometry and tsp only; bm_distance also needs
# this library. Deferred to the end of the top-level directory, when that target exists.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _vigil_link_bm_distance)
function(_vigil_link_bm_distance)
  if(TARGET bm_distance)
    target_link_libraries(bm_distance PRIVATE vigil_distance)
  endif()
endfunction()
