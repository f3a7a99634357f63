// One inspection-planning job end to end, the same code behind `vigil place`, `vigil tour`,
// `vigil plan` and the sweep runner: map -> free space -> visibility index -> guards (verified)
// -> distance matrix -> tour -> solution JSON (ALGORITHMS.md §1-§7).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/external/external_planner.hpp"
#include "experiments/pipeline/solution.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/range_model.hpp"
#include "geometry/visibility/visibility.hpp"
#include "tsp/chained_lk.hpp"

namespace vigil::experiments {

// The paper filters every map with r = 5 cm before placing guards (Sect. 5, ALGORITHMS.md §2).
constexpr double kPaperRelevance = 0.05;

// A loaded map, ready for visibility queries.
struct Environment {
  std::string map_spec;  // as given: a path or "generated:KIND:SEED"
  std::string map_file;  // the map file's absolute path; empty for a generated map
  geometry::FreeSpaceOptions free_space;
  geometry::Workspace workspace;
  std::unique_ptr<geometry::VisibilityIndex> index;
  std::vector<std::string> warnings;  // from the map loader (cleaned vertices)
  double load_s = 0, index_s = 0;
  // The raw W (issue 10 §1): the map as given, shrunk by the robot radius only, without the
  // polygon filter; built when the filter is on (relevance > 0), else W itself is the raw W.
  std::unique_ptr<geometry::Workspace> raw_workspace;
  std::unique_ptr<geometry::VisibilityIndex> raw_index;
  bool filtered() const { return raw_workspace != nullptr; }
  const geometry::Workspace& raw() const { return raw_workspace ? *raw_workspace : workspace; }
  const geometry::VisibilityIndex& raw_visibility() const { return raw_index ? *raw_index : *index; }
};
// Throws InputError for a bad map file.
Environment load_environment(const std::string& map_spec, const std::filesystem::path& maps_dir,
                             const geometry::FreeSpaceOptions& free_space);

struct PlacementSpec {
  std::string algorithm;  // a registry name; "external" with `command`
  geometry::RangeModel range;
  nlohmann::json overrides = nlohmann::json::object();  // planner parameters the caller set
  std::uint64_t seed = 1;
  std::optional<external::Command> command;  // an external planner (planners/EXTERNAL.md) instead
  // Cover what the plan leaves unseen of the raw W with extra guards (planners/repair), and tour
  // in the raw W. Off is the paper's procedure: plan, check and tour in the filtered W only.
  bool repair = false;
};
// Places and verifies guards (planners::plan_guards) and returns the solution document: map,
// workspace, range, disk_vertices, algorithm, params (resolved), seed, guards, coverage, stats,
// timing_s, version; for an external planner also "command" and "log" (its standard error);
// and, when the filter is on, raw_map: the guards checked in the raw W and, with spec.repair,
// repaired there (then "guards" is the repaired set and "coverage" its coverage of the raw W,
// "workspace": "raw"). Throws planners::ParamError / planners::PlannerError; for an external
// planner every failure, incomplete coverage included, is an external::ExternalPlannerError with
// its kind.
nlohmann::json place_guards(const Environment& env, const PlacementSpec& spec);
// True when the solution was repaired in the raw W ("workspace": {"repair": true}): its tour and
// coverage belong there.
bool repaired(const Solution& solution);

// Whether the tour runs over the dense n x n distance matrix or over sparse candidate lists with
// distances on demand (distance/tour.hpp). auto: sparse above kSparseTourThreshold guards.
enum class SparseMode { automatic, on, off };
// Above this many guards `auto` goes sparse. Measured (README "Many guards: the sparse tour",
// scripts/scale-tour on rus02 thinned to 2,972 and 5,944 guards): dense is faster at 3,000 (4.3 s
// against 5.3 s of CPU) and has the tighter bound, sparse is faster at 6,000 (8.1 s against
// 10.0 s) with 36 MB instead of 830 MB; the dense path holds two n x n matrices of doubles
// (16 n^2 bytes: 0.4 GB at 5,000, 1.6 GB at 10,000). Every test's tour stays dense.
constexpr int kSparseTourThreshold = 5000;

struct TourSpec {
  tsp::LkOptions lk;            // seed, time limit, kicks of the TSP solver
  bool tangent_pruning = true;  // roadmap pruning (same distances, fewer edges)
  SparseMode sparse = SparseMode::automatic;
};
// True when a tour over `guards` guards runs sparse under `mode`.
bool sparse_tour(SparseMode mode, std::size_t guards);
// Adds "tour" {order, length, lower_bound, lower_bound_kind, distances, exact, roadmap_nodes,
// roadmap_edges, path, and in sparse mode "sparse" (candidate statistics)} and timing_s.tour to
// `solution`, whose "guards" must lie in env's workspace (the raw W when the solution says
// "workspace": {"repair": true}), and, when the filter is on, raw_map.tour: which legs leave the
// raw W and by how much (distance/tour_check). Throws std::invalid_argument naming a guard
// outside W or guards in different parts of W.
void add_tour(nlohmann::json& solution, const Environment& env, const TourSpec& spec);

// The guards of a solution document, validated with the rest of it (solution_from_json);
// `source` names the document in InputError messages.
std::vector<geometry::Point> solution_guards(const nlohmann::json& solution, const std::string& source);

// The solution with every wall-clock field ("timing_s" objects at any depth) removed: the part
// that must be identical for equal inputs and seeds.
nlohmann::json without_timings(nlohmann::json solution);

const char* version();

}  // namespace vigil::experiments
