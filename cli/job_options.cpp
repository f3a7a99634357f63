#include "cli/job_options.hpp"

#include <filesystem>
#include <fstream>
#include <optional>

#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "experiments/external/child_process.hpp"
#include "planners/registry.hpp"

namespace vigil::cli {

namespace {

// KEY=VALUE, VALUE read as JSON when it parses (5, true, "x"), else as a plain string.
void add_param(nlohmann::json& params, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError("--param expects KEY=VALUE, got '" + text + "'");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
  params[key] = parsed.is_discarded() ? nlohmann::json(value) : parsed;
}

std::string planner_list() {
  std::string names;
  for (const auto& n : planners::planner_names()) names += (names.empty() ? "" : "|") + n;
  return names;
}

}  // namespace

void add_placement_options(po::options_description& options) {
  options.add_options()("algorithm,a", po::value<std::string>(), ("placement algorithm: " + planner_list()).c_str())(
      "command", po::value<std::string>(),
      "instead of --algorithm: an external planner, a command line split into words without a shell "
      "('...' and \"...\" quote; relative paths are relative to the current directory), e.g. "
      "--command \"python3 examples/planners/grid.py\". It reads protocol 1 on standard input and writes "
      "{\"guards\": [[x, y], ...]} on standard output (planners/EXTERNAL.md); --param KEY=VALUE passes "
      "unchecked. Its failures exit 1 (non-zero exit, signal, timeout, bad output, a guard outside W) or 4 "
      "(its guards leave W uncovered), with the reason and the end of its standard error")(
      "timeout", po::value<double>(),
      "with --command: seconds before the planner's process group gets SIGTERM, then SIGKILL 2 s later "
      "(default 600)")(
      "seed", seed_value(), "random seed of the placement (RDS, BP, greedy)")(
      "samples", po::value<int>(), "the same as --param samples=M (RDS: m; BP: m of Parts II-III; greedy: points per round)")(
      "boundary", po::value<double>(), "the same as --param boundary=B (BP: boundary distance b in metres)")(
      "mu-interior", po::value<double>(), "the same as --param mu_interior=X (BP: mu_I)")(
      "mu-exterior", po::value<double>(), "the same as --param mu_exterior=X (BP: mu_E)")(
      "reduce", po::bool_switch(), "run Part IV guard reduction (CPP-opt, RDS-opt; BP's default)")(
      "no-reduce", po::bool_switch(), "no guard reduction (CPP's and RDS's default; BP-notopt)")(
      "no-repair", po::bool_switch(),
      "plan, check and tour in the filtered map only, as the paper does. By default the guards are also "
      "checked in the unfiltered map (shrunk by the robot radius only); what they leave unseen there is "
      "covered by extra guards (raw_map.guards_repair) and the tour is computed there")(
      "param", po::value<std::vector<std::string>>()->composing(),
      "planner parameter KEY=VALUE (repeatable): every planner's parameters are listed at the end of this "
      "help and in configs/SCHEMA.md, e.g. CPP's partition=trapezoids (the paper's Seidel trapezoidal decomposition)");
}

experiments::PlacementSpec placement_spec(const po::variables_map& vm) {
  experiments::PlacementSpec spec;
  if (vm.count("algorithm") == vm.count("command"))
    throw UsageError("expected exactly one of --algorithm and --command (see --help)");
  spec.range = range_model(vm);
  spec.seed = vm["seed"].as<Seed>().value;
  spec.repair = !vm["no-repair"].as<bool>();
  if (vm["reduce"].as<bool>() && vm["no-reduce"].as<bool>()) throw UsageError("--reduce and --no-reduce conflict");
  auto& overrides = spec.overrides;
  if (vm.count("param"))
    for (const auto& p : vm["param"].as<std::vector<std::string>>()) add_param(overrides, p);
  if (vm.count("command")) {  // an external planner (planners/EXTERNAL.md)
    for (const char* flag : {"samples", "boundary", "mu-interior", "mu-exterior"})
      if (vm.count(flag))
        throw UsageError(std::string("--") + flag + " is a built-in planner's flag; pass --param KEY=VALUE to --command");
    if (vm["reduce"].as<bool>() || vm["no-reduce"].as<bool>())
      throw UsageError("--reduce / --no-reduce: Part IV is not run on an external planner's guards");
    external::Command command;
    try {
      command.argv = external::resolve_command(process::split_command_line(vm["command"].as<std::string>()),
                                               std::filesystem::current_path());
    } catch (const std::invalid_argument& e) {
      throw UsageError("--command: " + std::string(e.what()));
    }
    if (vm.count("timeout")) {
      command.timeout_s = vm["timeout"].as<double>();
      if (!(command.timeout_s > 0) || command.timeout_s > 1e7)
        throw UsageError("--timeout: expected seconds in (0, 1e7], got " + std::to_string(command.timeout_s));
    }
    spec.algorithm = "external";
    spec.command = std::move(command);
    return spec;
  }
  if (vm.count("timeout")) throw UsageError("--timeout applies to --command only");
  spec.algorithm = vm["algorithm"].as<std::string>();
  if (vm.count("samples")) overrides["samples"] = vm["samples"].as<int>();
  if (vm.count("boundary")) overrides["boundary"] = vm["boundary"].as<double>();
  if (vm.count("mu-interior")) overrides["mu_interior"] = vm["mu-interior"].as<double>();
  if (vm.count("mu-exterior")) overrides["mu_exterior"] = vm["mu-exterior"].as<double>();
  if (vm["reduce"].as<bool>()) overrides["reduce"] = true;
  if (vm["no-reduce"].as<bool>()) overrides["reduce"] = false;
  try {
    planners::resolve_params(spec.algorithm, overrides);  // unknown names and keys, wrong types
  } catch (const planners::ParamError& e) {
    throw UsageError(e.what());
  }
  return spec;
}

void add_tour_options(po::options_description& options) {
  options.add_options()("tsp-seed", seed_value(), "random seed of the TSP solver")(
      "time-limit", po::value<double>()->default_value(0),
      "seconds for the TSP search (0: none; a limit makes the tour depend on the machine)")(
      "kicks", po::value<long long>()->default_value(-1), "chained-LK kicks (< 0: one per guard, linkern's default)")(
      "no-pruning", po::bool_switch(), "keep non-tangent roadmap edges (slower, same distances)")(
      "sparse", po::value<std::string>()->default_value("auto"),
      ("auto|on|off: the tour over sparse candidate lists (the 10 guards nearest by shortest path, distances on "
       "demand, memory O(n)) instead of the n x n matrix; auto: above " +
       std::to_string(experiments::kSparseTourThreshold) +
       " guards. The sparse tour's lower bound is the Held-Karp bound of the straight-line distances")
          .c_str());
}

experiments::TourSpec tour_spec(const po::variables_map& vm) {
  experiments::TourSpec spec;
  spec.lk.seed = vm["tsp-seed"].as<Seed>().value;
  spec.lk.time_limit = vm["time-limit"].as<double>();
  spec.lk.kicks = vm["kicks"].as<long long>();
  if (!(spec.lk.time_limit >= 0)) throw UsageError("--time-limit: must be >= 0 seconds");
  spec.tangent_pruning = !vm["no-pruning"].as<bool>();
  const std::string sparse = vm["sparse"].as<std::string>();
  if (sparse == "auto") spec.sparse = experiments::SparseMode::automatic;
  else if (sparse == "on") spec.sparse = experiments::SparseMode::on;
  else if (sparse == "off") spec.sparse = experiments::SparseMode::off;
  else throw UsageError("--sparse: expected auto, on or off, not '" + sparse + "'");
  return spec;
}

experiments::Environment load_environment(const po::variables_map& vm, const geometry::FreeSpaceOptions& free_space) {
  auto env = experiments::load_environment(vm["map"].as<std::string>(), vm["maps-dir"].as<std::string>(), free_space);
  for (const auto& w : env.warnings) std::cerr << "warning: " << w << "\n";
  return env;
}

nlohmann::json place_or_explain(const experiments::Environment& env, const experiments::PlacementSpec& spec) {
  try {
    return experiments::place_guards(env, spec);
  } catch (const planners::ParamError& e) {
    throw UsageError(e.what());
  } catch (const external::ExternalPlannerError& e) {
    // The planner's output is an input to us: exit 1, or 4 when its guards leave W uncovered.
    throw ExitError(e.kind == "external_coverage" ? 4 : 1, e.what() + std::string(" [") + e.kind + "]");
  } catch (const planners::PlannerError& e) {
    std::cerr << "vigil: planner stats so far: " << e.stats.dump() << "\n";
    throw;
  }
}

void write_solution(const po::variables_map& vm, const nlohmann::json& solution) {
  if (!vm.count("output")) {
    print_json(solution);
    return;
  }
  const std::string path = vm["output"].as<std::string>();
  write_output_file(path, solution.dump(2) + "\n");
  std::cout << solution.value("algorithm", "guards") << ": " << solution["guards"].size() << " guards";
  if (solution.contains("coverage")) std::cout << ", covered fraction " << solution["coverage"]["covered_fraction"].get<double>();
  if (solution.contains("tour"))
    std::cout << ", tour " << solution["tour"]["length"].get<double>() << " m (lower bound "
              << solution["tour"]["lower_bound"].get<double>() << ")";
  if (solution.contains("raw_map") && solution["raw_map"].is_object()) {
    const auto& raw = solution["raw_map"];
    // A solution written by an older vigil, or a bare guard file, has no raw coverage here.
    const auto number = [&](const char* block, const char* key) -> std::optional<double> {
      const auto b = raw.find(block);
      if (b == raw.end() || !b->is_object()) return std::nullopt;
      const auto v = b->find(key);
      return v != b->end() && v->is_number() ? std::optional<double>(v->get<double>()) : std::nullopt;
    };
    std::cout << "; in the unfiltered map:";
    if (raw.contains("guards_repair") && raw["guards_repair"].is_number() && raw.contains("guards_moved"))
      std::cout << " " << raw["guards_repair"].get<std::size_t>() << " guards added, " << raw["guards_moved"].get<std::size_t>()
                << " moved,";
    if (const auto f = number("coverage", "covered_fraction")) std::cout << " covered fraction " << *f << ",";
    if (const auto legs = number("tour", "legs_outside")) std::cout << " " << *legs << " tour legs outside";
  }
  std::cout << " -> " << path << "\n";
}

}  // namespace vigil::cli
