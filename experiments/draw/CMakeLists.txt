# vigil_draw: Cairo pictures of plans (Figs. 1, 6, 11-14) and bar charts (Fig. 8). Kept out of
# geometry/, which must not depend on later stages or on a drawing library.
add_library(vigil_draw draw.cpp)
target_include_directories(vigil_draw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_draw PUBLIC vigil_geometry PRIVATE PkgConfig::CAIRO)
