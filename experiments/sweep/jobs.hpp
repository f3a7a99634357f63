// The jobs of a sweep: every (map, range, algorithm, seed) of a config in one fixed order, each
// with the deterministic id of experiments/README.md ("dense/d=4/RDS-opt/seed=3"), and the
// deterministic 1/N of them that `--shard I/N` runs.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep/config.hpp"

namespace vigil::sweep {

struct Job {
  std::size_t index = 0;  // position in enumerate_jobs(config)
  std::string id;
  std::size_t map = 0, algorithm = 0;  // into config.maps / config.algorithms
  double range = 0;
  std::uint64_t seed = 0;
  nlohmann::json overrides;  // the algorithm's params plus the map's BP boundary b, if any
};

// Map-major (then the map's ranges, algorithm, seed, each in config order), so that a worker taking jobs in
// order reuses its loaded map.
std::vector<Job> enumerate_jobs(const SweepConfig& config);

std::string job_id(const std::string& map_label, double range, const std::string& algorithm_label, std::uint64_t seed);
// solutions/ file name of a job: its id with '/' replaced by '_'.
std::string solution_file_name(const std::string& id);

struct Shard {
  int index = 1, count = 1;  // 1-based I of N
};
// Parses "I/N" with 1 <= I <= N; nullopt otherwise.
std::optional<Shard> parse_shard(const std::string& text);
// Jobs whose index mod N == I - 1.
std::vector<Job> shard_jobs(const std::vector<Job>& jobs, Shard shard);

}  // namespace vigil::sweep
