# vigil_tables: sweep records (runs.jsonl) -> the paper's tables as Markdown and CSV, and the
# comparison with the paper's own numbers (experiments/README.md). No drawing here: the Fig. 8
# charts are drawn by experiments/draw from ratios_by_range().
add_library(vigil_tables records.cpp table.cpp paper.cpp tables.cpp)
target_include_directories(vigil_tables PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_tables PUBLIC vigil_record nlohmann_json::nlohmann_json)
