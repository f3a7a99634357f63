# Google Benchmark suites (run with scripts/bench). Each bm_*.cpp is one executable.
file(GLOB VIGIL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bm_*.cpp)
foreach(source ${VIGIL_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vigil_geometry vigil_tsp benchmark::benchmark)
endforeach()
