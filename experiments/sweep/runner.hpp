// `vigil sweep` and `vigil merge`: run the jobs of a config over worker processes into an
// output directory (experiments/README.md layout), resume a killed sweep, combine shards.
// Worker processes (fork), not threads: each has its own CGAL state and map cache, and a crash
// takes down one job, which is then recorded as failed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep/jobs.hpp"

namespace vigil::sweep {

struct SweepOptions {
  std::filesystem::path config;
  std::filesystem::path maps_dir;
  std::filesystem::path out_dir;
  int workers = 1;
  std::optional<Shard> shard;
  bool resume = false;
  bool progress = true;       // on stderr
  bool dry_run = false;       // validate and count the jobs, write nothing
  // Seconds a job may run before its worker is killed and the job recorded as failed
  // ("timeout"); 0: no limit. A limit makes the set of ok records depend on the machine.
  double job_timeout = 0;
  std::string command_line;   // for the manifest
};

struct SweepSummary {
  std::size_t jobs = 0;      // in this shard
  std::size_t skipped = 0;   // already in runs.jsonl (--resume)
  std::size_t ran = 0;
  std::size_t failed = 0;    // of those that ran
  double seconds = 0;
};

// Throws InputError for a bad config or an output directory that holds other work.
SweepSummary run_sweep(const SweepOptions& options);

struct MergeSummary {
  std::size_t records = 0, duplicates = 0, expected = 0;  // expected: jobs of the config
};
// Combines the outputs `dirs` into `out`: identical resolved configs required, records deduped by
// job id (differing duplicates, timings aside, are an InputError), runs.jsonl sorted by job id,
// kept solution files copied.
MergeSummary merge_outputs(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs);

// Where relative map paths of a config are looked up when --maps-dir is not given:
// $VIGIL_MAPS_DIR, else $VIGIL_SHARED_DIR/maps, else ../shared/maps beside the source tree.
std::filesystem::path default_maps_dir();

// version, git commit, compiler, dependency versions, host, start time.
nlohmann::json manifest_base();

}  // namespace vigil::sweep
