# Google Benchmark suites (run with scripts/bench). Each bm_*.cpp is one executable.
file(GLOB VIGIL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bm_*.cpp)
foreach(source ${VIGIL_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vigil_geometry vigil_tsp benchmark::benchmark)
endforeach()
# bm_planners runs whole placements through the pipeline's map loading. This directory is added
# after experiments/pipeline (top-level CMakeLists.txt), so the target exists here and needs no
# deferred call; it brings vigil_planners and vigil_distance along.
target_link_libraries(bm_planners PRIVATE vigil_pipeline)
