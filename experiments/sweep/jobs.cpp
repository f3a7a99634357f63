#include "experiments/sweep/jobs.hpp"

#include <charconv>

#include "common/range_json.hpp"
#include "planners/registry.hpp"

namespace vigil::sweep {

std::string job_id(const std::string& map_label, double range, const std::string& algorithm_label, std::uint64_t seed) {
  return map_label + "/d=" + range_to_text(range) + "/" + algorithm_label + "/seed=" + std::to_string(seed);
}

std::string solution_file_name(const std::string& id) {
  std::string name = id;
  for (char& c : name)
    if (c == '/') c = '_';
  return name + ".json";
}

std::vector<Job> enumerate_jobs(const SweepConfig& config) {
  std::vector<Job> jobs;
  // Which planners take a boundary distance (BP's b, Table 4): decided by their parameters.
  std::vector<bool> takes_boundary;
  for (const auto& a : config.algorithms)
    takes_boundary.push_back(!a.command &&  // an external planner's params are its own
                             planners::resolve_params(a.planner, nlohmann::json::object()).contains("boundary"));
  for (std::size_t m = 0; m < config.maps.size(); ++m)
    for (const double d : config.maps[m].ranges)
      for (std::size_t a = 0; a < config.algorithms.size(); ++a) {
        const auto& algorithm = config.algorithms[a];
        nlohmann::json overrides = algorithm.params;
        // An explicit boundary in the algorithm's params wins over the map's table.
        if (takes_boundary[a] && !overrides.contains("boundary"))
          if (const auto b = config.boundary_for(m, d)) overrides["boundary"] = *b;
        for (const auto seed : algorithm.seeds) {
          Job job;
          job.index = jobs.size();
          job.id = job_id(config.maps[m].label, d, algorithm.label, seed);
          job.map = m;
          job.algorithm = a;
          job.range = d;
          job.seed = seed;
          job.overrides = overrides;
          jobs.push_back(std::move(job));
        }
      }
  return jobs;
}

std::optional<Shard> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  Shard s;
  const char* begin = text.data();
  const char* mid = begin + slash;
  const char* end = begin + text.size();
  auto a = std::from_chars(begin, mid, s.index);
  auto b = std::from_chars(mid + 1, end, s.count);
  if (a.ec != std::errc() || a.ptr != mid || b.ec != std::errc() || b.ptr != end) return std::nullopt;
  if (s.count < 1 || s.index < 1 || s.index > s.count) return std::nullopt;
  return s;
}

std::vector<Job> shard_jobs(const std::vector<Job>& jobs, Shard shard) {
  std::vector<Job> out;
  for (const auto& job : jobs)
    if (job.index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1)) out.push_back(job);
  return out;
}

}  // namespace vigil::sweep
