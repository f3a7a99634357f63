// A sweep config (configs/SCHEMA.md): maps x ranges x algorithms x seeds plus TSP, disturbance
// and output settings. load_config validates everything before any job runs and reports the
// first problem as InputError "CONFIG: $.json.path: problem".
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/disturbance/disturbance.hpp"
#include "experiments/external/external_planner.hpp"
#include "geometry/free_space/workspace.hpp"
#include "tsp/chained_lk.hpp"

namespace vigil::sweep {

// One row of a map's BP boundary table: b for d == range, or for every d <= up_to.
struct BoundaryRule {
  std::optional<double> range;  // exact match (e.g. dense: b = 0.5 at d = 4, Appendix B)
  std::optional<double> up_to;  // d <= up_to, may be inf (Table 4: "d <= 2", "d > 2")
  double b = 0;
};

struct MapEntry {
  std::string spec;   // as in the config: relative to --maps-dir, absolute, or generated:KIND:SEED
  std::string label;  // the job id's first component
  std::vector<BoundaryRule> bp_boundary;  // first matching rule wins; none: BP's own default
  std::vector<double> ranges;  // this map's subset of the config's ranges (all of them by default)
};

struct AlgorithmEntry {
  std::string label;    // e.g. "RDS-opt"; the job id's third component
  std::string planner;  // registry name; "external" for a command
  // With "command" instead of "planner" (planners/EXTERNAL.md): the resolved command and its
  // time limit; params then pass to it as given, unchecked.
  std::optional<external::Command> command;
  nlohmann::json params = nlohmann::json::object();  // overrides, validated by resolve_params
  std::vector<std::uint64_t> seeds;                  // the config's seeds unless given here
};

struct RangeFractions {
  double range = 0;
  std::vector<double> fractions;
};

struct DisturbanceConfig {
  std::vector<disturbance::PositionSettings> position;  // one per (sigma_a, sigma_r) pair, metres
  std::vector<double> position_ranges;                  // the d's position runs at; empty: all
  std::vector<RangeFractions> range_reduction;          // §8.2 fractions per d
  // Ranges that have position settings / range fractions.
  bool position_applies(double range) const;
  const std::vector<double>* fractions_for(double range) const;
};

struct TspConfig {
  std::uint64_t seed = 1;
  long long kicks = -1;     // < 0: one per guard (linkern's default)
  double time_limit = 0;    // seconds, 0: none (a limit makes tours machine-dependent)
  bool tangent_pruning = true;
  tsp::LkOptions lk() const;
};

struct SweepConfig {
  std::string source;  // the file name used in messages
  std::string description;
  std::vector<MapEntry> maps;
  std::vector<double> ranges;  // metres, inf for unlimited
  int disk_vertices = 24;
  geometry::FreeSpaceOptions workspace;
  // workspace.repair: cover and tour in the raw (unfiltered) W too (issue 10 §1); off, the
  // default, is the paper's procedure, and every record still carries the raw-map check.
  bool repair = false;
  std::vector<AlgorithmEntry> algorithms;
  std::vector<std::uint64_t> seeds;
  TspConfig tsp;
  DisturbanceConfig disturbance;
  bool keep_solutions = false;
  nlohmann::json resolved;  // every default filled in; loading it again gives the same config

  // b for BP on map m at range d, if the map's table has a rule for d.
  std::optional<double> boundary_for(std::size_t map, double range) const;
};

// Parses and validates `config` (the document read from `source`). Map files are looked up under
// `maps_dir` and parsed, so that a missing or broken map is reported before anything runs.
// Relative paths in an algorithm's "command" are resolved against the folder of `source`
// (external::resolve_command).
SweepConfig parse_config(const nlohmann::json& config, const std::string& source, const std::filesystem::path& maps_dir);
// Reads the file, then parse_config. `source` defaults to the path as given.
SweepConfig load_config(const std::filesystem::path& path, const std::filesystem::path& maps_dir);
// JSON text in memory, then parse_config (tests, the fuzzer).
SweepConfig parse_config_text(std::string_view text, const std::string& source, const std::filesystem::path& maps_dir);

// The BP boundary tables the paper states, by map label: Table 4 (jh, ta, pb) and Appendix B
// (dense: b = 0.5 at d = 4; potholes: b = 1 at d = 2). Empty for any other label.
std::vector<BoundaryRule> paper_boundary_rules(const std::string& label);

}  // namespace vigil::sweep
