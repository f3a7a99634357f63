// The solution document (what `vigil place`, `plan` and `tour` write and a sweep keeps) as one
// typed value with one reader and one writer, so that every consumer takes W, the range model,
// the guards and the tour from the same validated fields instead of re-reading the JSON its own way.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/kernel.hpp"
#include "geometry/visibility/range_model.hpp"

namespace vigil::experiments {

// "workspace": the W the guards were planned in (the polygon filter and the robot radius the
// map was turned into W with) and whether they were repaired in the raw W, where then their
// coverage and tour belong (issue 10 §1).
struct SolutionWorkspace {
  geometry::FreeSpaceOptions free_space;  // "relevance", "filter" ("paper" | "inside"), "robot_radius"
  double area = 0;                        // |W| in m^2
  bool repair = false;
};

struct Solution {
  std::string map;                            // as given: a path or "generated:KIND:SEED"
  std::optional<SolutionWorkspace> workspace;  // absent in a bare guard file
  std::optional<geometry::RangeModel> range;   // "range" (metres or "inf") and "disk_vertices"
  std::string algorithm;
  nlohmann::json params;  // resolved planner parameters (an object; null when absent)
  std::optional<std::uint64_t> seed;
  std::vector<geometry::Point> guards;
  // "tour.path": the closed path of the tour in W, read and validated once (absent without a tour
  // or in a document written before paths were kept); its other tour fields stay in `rest`.
  std::optional<std::vector<geometry::Point>> tour_path;
  // Blocks the stages write and readers pass on as they are: coverage, stats, timing_s, raw_map,
  // tour, command, log, version and any key this version does not know (null when absent).
  nlohmann::json rest = nlohmann::json::object();

  // The sliver tolerance the guards were verified with (params.area_tolerance, else ε_A).
  double area_tolerance() const;
  // The free-space options of the W the plan holds in: the one it was planned in, unfiltered
  // (relevance 0: the raw W) after a repair (issue 10 §1); nullopt for a bare guard file.
  std::optional<geometry::FreeSpaceOptions> held_in() const;
};

// Reads and validates every typed field; a document with only "guards" (a bare guard file) is a
// solution too. Throws InputError naming `source` and the key.
Solution solution_from_json(const nlohmann::json& document, const std::string& source);
// The document: the typed fields under their keys, then `rest` unchanged.
nlohmann::json to_json(const Solution& solution);

}  // namespace vigil::experiments
