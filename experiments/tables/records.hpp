// Job records of a sweep (experiments/README.md, one JSON object per line of runs.jsonl) read
// into plain values, validated field by field, and sorted by job id so that every table is a
// function of the set of records, not of the order in which workers finished.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/record/job_record.hpp"

namespace vigil::experiments::tables {

// The record itself is experiments::JobRecord (experiments/record/job_record.hpp), found here
// unqualified from the enclosing namespace.

// Reads every line of `file` (blank lines are skipped), sorted by job id. Throws InputError for a
// missing file, a line that is not JSON (a torn write), a bad field, a duplicate job id or a file
// without records.
std::vector<JobRecord> load_runs(const std::filesystem::path& file);

// The CPP reference of every ratio (ALGORITHMS.md §7): planner "cpp" without Part IV reduction.
bool is_cpp_reference(const JobRecord& r);

// The CPP partition a record ran with (params "partition", e.g. "trapezoids"), or "not recorded"
// for records written before the parameter existed (those ran the merged triangulation).
std::string cpp_partition(const JobRecord& r);

// The RDS sample count m of Table 3, when the record is plain RDS (no reduction).
std::optional<int> rds_samples(const JobRecord& r);

}  // namespace vigil::experiments::tables
