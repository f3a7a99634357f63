// The command-line face of experiments/pipeline, shared by `vigil place`, `vigil tour` and
// `vigil plan`: placement flags (algorithm, seed, planner parameters) and tour flags (TSP seed,
// budget), and writing a solution document.
#pragma once

#include "cli/cli_common.hpp"
#include "experiments/pipeline/pipeline.hpp"

namespace vigil::cli {

// --algorithm, --seed, --samples, --boundary, --mu-interior, --mu-exterior, --reduce,
// --no-reduce, --param KEY=VALUE.
void add_placement_options(po::options_description& options);
// Validates the flags and the planner parameters (UsageError) before any map is loaded.
experiments::PlacementSpec placement_spec(const po::variables_map& vm);

// --tsp-seed, --time-limit, --kicks, --no-pruning, --sparse: the same names in `vigil tour` and
// `vigil plan` (where --seed is the placement's).
void add_tour_options(po::options_description& options);
experiments::TourSpec tour_spec(const po::variables_map& vm);

// Loads MAP (and --maps-dir) into the workspace `free_space` describes; prints loader warnings.
experiments::Environment load_environment(const po::variables_map& vm, const geometry::FreeSpaceOptions& free_space);

// Places guards, turning planner errors into messages (ParamError -> UsageError; PlannerError
// prints the planner's stats so far and propagates).
nlohmann::json place_or_explain(const experiments::Environment& env, const experiments::PlacementSpec& spec);

// Writes `solution` to --output (and a one-line summary to stdout), or prints it as JSON.
void write_solution(const po::variables_map& vm, const nlohmann::json& solution);

}  // namespace vigil::cli
