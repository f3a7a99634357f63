// Job records of a sweep (experiments/README.md, one JSON object per line of runs.jsonl) read
// into plain values, validated field by field, and sorted by job id so that every table is a
// function of the set of records, not of the order in which workers finished.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vigil::experiments::tables {

// One entry of "disturbance.position" (ALGORITHMS.md §8.1, Table 7). Sigmas are in metres.
struct PositionDisturbance {
  double sigma_a = 0, sigma_r = 0;
  std::string mode;     // accuracy draw: "per_guard" or once per solution
  std::string outside;  // policy for a perturbed guard outside W ("nearest", ...)
  int repetitions = 0;
  double coverage_pct_mean = 0, coverage_pct_sd = 0;
  int moved_into_w = 0;
  int dropped = 0;  // guards that saw nothing after falling outside W (policy sees_nothing)
};

// One entry of "disturbance.range" (ALGORITHMS.md §8.2, Table 8).
struct RangeReduction {
  double fraction = 0, range = 0, coverage_pct = 0;
};

struct JobRecord {
  std::string source;  // "FILE:LINE", for messages
  std::string job, map, map_label, algorithm, planner;
  double range = 0;  // +inf for "inf"
  int disk_vertices = 0;
  nlohmann::json params = nlohmann::json::object();
  std::uint64_t seed = 0;
  bool ok = false;
  std::string error;                   // failed records only
  std::string error_kind, error_stage; // failed records, when the sweep says (experiments/sweep/README.md)
  int guards = 0;                      // ok records only
  std::optional<double> tour_length;   // absent when the job planned no tour
  // Robust placement (robust_sigma > 0, issue 12 §4): the shrunk range d' the guards were planned
  // and verified at ("coverage.range"); absent for a plan at the nominal range.
  std::optional<double> planned_range;
  std::string solution_file;           // kept solution, relative to the sweep folder; "" when none
  nlohmann::json map_properties;       // object or null
  nlohmann::json timing;               // "timing_s": object or null; the only nondeterministic field
  std::vector<PositionDisturbance> position;
  std::vector<RangeReduction> range_reduction;
};

// Parses one record; throws InputError(file, line, "field \"x\": problem").
JobRecord parse_record(const nlohmann::json& j, const std::string& file, int line);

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
