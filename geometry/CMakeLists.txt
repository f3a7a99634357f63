# vigil_geometry: stages 1-3 (map, free space, visibility, regions, coverage).
# The only library that names CGAL or Clipper types.
file(GLOB_RECURSE VIGIL_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vigil_geometry ${VIGIL_GEOMETRY_SOURCES})
target_include_directories(vigil_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_geometry PUBLIC CGAL::CGAL PkgConfig::POLYCLIPPING)
