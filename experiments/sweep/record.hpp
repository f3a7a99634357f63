// One sweep job end to end, as a worker runs it: place + verify guards, tour, disturbance
// experiments, and its JobRecord (experiments/record; one line of runs.jsonl). Failures become
// records with status "failed" rather than exceptions, so that no job is ever dropped.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/pipeline/pipeline.hpp"
#include "experiments/record/job_record.hpp"
#include "experiments/sweep/config.hpp"
#include "experiments/sweep/jobs.hpp"

namespace vigil::sweep {

using experiments::JobRecord;

// Loaded maps of one worker, each loaded once (a map's visibility index serves every job on it).
class EnvironmentCache {
 public:
  struct Entry {
    experiments::Environment env;
    nlohmann::json properties;  // the record's "map_properties" (Table 2 columns and W's)
  };
  EnvironmentCache(const SweepConfig& config, std::filesystem::path maps_dir)
      : config_(config), maps_dir_(std::move(maps_dir)) {}
  // Loads on first use; `loaded` tells whether this call did the loading.
  const Entry& get(std::size_t map, bool* loaded = nullptr);

 private:
  const SweepConfig& config_;
  std::filesystem::path maps_dir_;
  std::map<std::size_t, Entry> entries_;
};

// A failed record: the header every record has (job, map, map_label, range, disk_vertices,
// algorithm, planner, params, seed), status "failed", "error" and "error_kind".
JobRecord failed_record(const SweepConfig& config, const Job& job, const std::string& kind, const std::string& message);

// Runs the job and returns its record; never throws for a job that fails. When the config keeps
// solutions, writes out_dir/solutions/<id>.json (atomically, by rename).
JobRecord run_job(const SweepConfig& config, const Job& job, EnvironmentCache& cache,
                  const std::filesystem::path& out_dir);

}  // namespace vigil::sweep
