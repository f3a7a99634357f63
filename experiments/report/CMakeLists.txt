# vigil_report: one self-contained HTML page of a sweep (vigil report): provenance, every table of
# vigil_tables with the paper's values beside ours, and figures handed in as SVG documents. No
# drawing and no file access here: cli/cmd_report.cpp gathers, this renders.
add_library(vigil_report report.cpp)
target_include_directories(vigil_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_report PUBLIC vigil_tables nlohmann_json::nlohmann_json)
