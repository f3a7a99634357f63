# vigil_record: the job record (one line of runs.jsonl) as a typed value with one writer (the
# sweep) and one reader (tables, report, figures).
add_library(vigil_record job_record.cpp)
target_include_directories(vigil_record PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vigil_record PUBLIC nlohmann_json::nlohmann_json)
