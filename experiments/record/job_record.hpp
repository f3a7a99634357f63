// The run record of one sweep job (one line of runs.jsonl, format in experiments/README.md) as one
// typed value with one writer (`to_json`, used by the sweep) and one reader (`job_record_from_json`,
// used by `vigil tables`, `vigil report` and the figures), so that the two cannot drift apart.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vigil::experiments {

// One entry of "disturbance.position" (ALGORITHMS.md §8.1, Table 7). Sigmas are in metres.
struct PositionDisturbance {
  double sigma_a = 0, sigma_r = 0;
  std::string mode = "per_guard";  // accuracy draw: "per_guard" or once per solution
  std::string outside = "nearest";  // policy for a perturbed guard outside W ("nearest", ...)
  int repetitions = 0;
  std::vector<double> coverage_pct;  // one per repetition (absent in hand-made records)
  double coverage_pct_mean = 0, coverage_pct_sd = 0;
  std::optional<double> coverage_pct_min;
  int outside_w = 0;     // perturbed positions that fell outside W, summed over repetitions
  int moved_into_w = 0;  // guards replaced by the nearest point of W
  int dropped = 0;       // guards that saw nothing after falling outside W (policy sees_nothing)
};

// One entry of "disturbance.range" (ALGORITHMS.md §8.2, Table 8).
struct RangeReduction {
  double fraction = 0, range = 0, coverage_pct = 0;
};

// "tour": what a record keeps of the solution's tour (the order and path stay in the solution).
struct RecordTour {
  double length = 0;
  std::optional<double> lower_bound;  // null when no bound was computed
  std::string lower_bound_kind, distances;  // distances: "dense" | "sparse"
  bool exact = false;
  std::uint64_t tsp_seed = 0;
  std::uint64_t roadmap_nodes = 0, roadmap_edges = 0;
};

struct JobRecord {
  std::string source;  // "FILE:LINE" of a record that was read, for messages; never written
  // The header every record has, "ok" or "failed" (experiments/sweep/record.hpp).
  std::string job, map, map_label, algorithm, planner;
  double range = 0;  // +inf for "inf"
  int disk_vertices = 0;
  nlohmann::json params = nlohmann::json::object();
  std::uint64_t seed = 0;
  std::optional<std::vector<std::string>> command;  // an external planner's argv (planners/EXTERNAL.md)
  bool ok = false;
  // Failed records only.
  std::string error;                    // the message
  std::string error_kind, error_stage;  // when the sweep says (experiments/sweep/README.md)
  nlohmann::json error_stats;           // the planner's stats at the failure; null when none
  // Ok records only.
  int guards = 0;
  nlohmann::json coverage;  // the solution's "coverage" block (object; null in hand-made records)
  nlohmann::json raw_map;   // the plan checked in the map as given (issue 10 §1); null when absent
  std::optional<RecordTour> tour;  // absent when the job planned no tour
  nlohmann::json stats;            // the planner's stats; null when absent
  std::vector<PositionDisturbance> position;
  std::vector<RangeReduction> range_reduction;
  // Both.
  nlohmann::json log;         // an external planner's standard error; null when none
  std::string solution_file;  // kept solution, relative to the sweep folder; "" when none
  nlohmann::json map_properties;  // object or null
  nlohmann::json timing;          // "timing_s": object or null; the only nondeterministic field

  std::optional<double> tour_length() const { return tour ? std::optional<double>(tour->length) : std::nullopt; }
  // Robust placement (robust_sigma > 0, issue 12 §4): the shrunk range d' the guards were planned
  // and verified at ("coverage.range"); nullopt for a plan at the nominal range.
  std::optional<double> planned_range() const;
};

// The record as one JSON object (keys sorted, so the bytes follow from the values).
nlohmann::json to_json(const JobRecord& record);

// Reads and validates one record; throws InputError(file, line, "field \"x\": problem").
JobRecord job_record_from_json(const nlohmann::json& j, const std::string& file, int line);

}  // namespace vigil::experiments
