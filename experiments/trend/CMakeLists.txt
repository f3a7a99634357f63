# vigil_trend: the benchmark history (experiments/bench/history/*.jsonl): its line format, the
# reader that refuses a malformed line with file:line, a scripts/bench run turned into entries, and
# the regression rule against the noise band of the last entries. No drawing and no CLI here.
add_library(vigil_trend history.cpp)
target_include_directories(vigil_trend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_trend PUBLIC nlohmann_json::nlohmann_json)
