// Shared plumbing of the vigil subcommands: option parsing with Boost.Program_options, the
// common value formats (ranges with "inf"), JSON output and the uniform error exit.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.hpp"
#include "common/range_json.hpp"
#include "experiments/pipeline/solution.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/range_model.hpp"

namespace vigil::cli {

namespace po = boost::program_options;

// Thrown for a bad command line; main prints "vigil <cmd>: message" and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A failure with its own exit code (e.g. an external planner's: 1, or 4 for incomplete coverage);
// main prints "vigil <cmd>: message" and exits with `code`.
struct ExitError : std::runtime_error {
  ExitError(int code_, const std::string& message) : std::runtime_error(message), code(code_) {}
  int code;
};

// Parses `args` against `options` (+ positional names). Handles --help by printing `usage` and
// the option list (then `epilog`, e.g. the planner parameters); returns false then. Unknown
// options and missing required ones throw UsageError.
bool parse_args(const Args& args, const std::string& usage, const po::options_description& options,
                const po::positional_options_description& positional, po::variables_map& vm,
                const std::string& epilog = "");

// A visibility range on the command line: a positive number of metres, or "inf"
// (common/range_json.hpp). Throws UsageError otherwise.
double parse_range(const std::string& text, const std::string& option_name);

// The options every command that works on a workspace shares: positional MAP, --maps-dir,
// --relevance (polygon filter) and --robot-radius. `relevance_default` is what the command uses
// when --relevance is not given (free_space_options' default_relevance), shown in --help as is.
void add_workspace_options(po::options_description& options, po::positional_options_description& positional,
                           const std::string& relevance_default = "0: off");
geometry::Workspace load_workspace(const po::variables_map& vm, const geometry::FreeSpaceOptions& options);
geometry::Workspace load_workspace(const po::variables_map& vm);
// The free-space options of those flags; `default_relevance` applies when --relevance is not given.
// --filter paper|inside (UsageError otherwise).
bool inside_filter(const po::variables_map& vm);
geometry::FreeSpaceOptions free_space_options(const po::variables_map& vm, double default_relevance);
// The workspace a solution's guards were placed in (`held` false: what `vigil tour` plans in,
// checking the raw W beside it) or hold in (`held` true: the raw W after a repair, what coverage
// and draw check; Solution::held_in): its "workspace" (relevance, filter, robot radius) where the
// command line left the flag at its default, else free_space_options(vm, default_relevance).
geometry::FreeSpaceOptions solution_free_space(const po::variables_map& vm, const experiments::Solution& solution,
                                               double default_relevance, bool held);

// --range D|inf and --disk-vertices K.
void add_range_options(po::options_description& options);
geometry::RangeModel range_model(const po::variables_map& vm);

// A random seed: an integer in [0, 2^64 - 1]. Boost would wrap "-1" to 2^64 - 1 for a uint64_t
// option; this type refuses a sign, a fraction or anything out of range as a bad command line.
struct Seed {
  std::uint64_t value = 1;
};
void validate(boost::any& out, const std::vector<std::string>& values, Seed*, int);
// po::value<Seed> with a default.
po::typed_value<Seed>* seed_value(std::uint64_t default_seed = 1);

// Runs a subcommand body, turning exceptions into messages on stderr and exit codes:
// InputError -> 1 (bad file), UsageError and ParameterError -> 2 (bad command line), ExitError -> its
// code, anything else -> 3.
int guarded(const std::string& command, const std::function<int()>& body);

// Writes JSON with 2-space indent and a newline, or `text` when not in JSON mode.
void print_json(const nlohmann::json& j);

}  // namespace vigil::cli
