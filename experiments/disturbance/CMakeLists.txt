# vigil_disturbance: ALGORITHMS.md §8 position perturbation and range reduction of a solution,
# run by the sweep for every job that asks for them.
add_library(vigil_disturbance disturbance.cpp)
target_include_directories(vigil_disturbance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_disturbance PUBLIC vigil_geometry)
