// Entry point of the `vigil` tool: dispatches to one subcommand per pipeline stage.
#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

#include "cli/commands.hpp"
#include "common/output_file.hpp"

namespace {

const std::map<std::string, std::pair<int (*)(const vigil::cli::Args&), const char*>>& commands() {
  using namespace vigil::cli;
  static const std::map<std::string, std::pair<int (*)(const Args&), const char*>> table = {
      {"map", {run_map, "map info | filter | generate: inspect, simplify or create maps"}},
      {"visibility", {run_visibility, "range-d visibility region of one point"}},
      {"coverage", {run_coverage, "exact coverage of a map by a guard set"}},
      {"place", {run_place, "place guards: bp | cpp | rds [--reduce|--no-reduce] -> SOLUTION.json"}},
      {"plan", {run_plan, "place guards and plan the inspection tour over them -> SOLUTION.json"}},
      {"tour", {run_tour, "inspection tour over the guards of a solution (shortest paths in W + TSP)"}},
      {"sweep", {run_sweep, "run every job of a sweep config -> OUT/runs.jsonl (resume, shards, -j N)"}},
      {"merge", {run_merge, "combine sweep shard outputs: vigil merge OUT DIR..."}},
      {"tables", {run_tables, "the paper's tables, comparison sheet and Fig. 8 charts of a sweep: vigil tables DIR"}},
      {"report", {run_report, "one self-contained HTML page of a sweep: tables beside the paper's, figures: vigil report DIR"}},
      {"bench", {run_bench, "bench record | trend: benchmark history, regression check against its noise band, trend charts"}},
      {"draw", {run_draw, "draw a map with guards, visibility/coverage and tour -> OUT.svg|.png|.pdf"}},
      {"tsp", {run_tsp, "solve a TSPLIB instance with chained Lin-Kernighan"}},
      {"params", {run_params, "every planner's parameters: type, allowed values, default, meaning"}},
  };
  return table;
}

void print_usage(std::ostream& out) {
  out << "usage: vigil COMMAND [ARGS...]   (vigil COMMAND --help for details)\n\ncommands:\n";
  for (const auto& [name, entry] : commands()) out << "  " << name << std::string(12 - name.size(), ' ') << entry.second << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "vigil " << VIGIL_VERSION << "\n";
    return 0;
  }
  const auto it = commands().find(name);
  if (it == commands().end()) {
    std::cerr << "vigil: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return 2;
  }
  const int status = it->second.first(vigil::cli::Args(argv + 2, argv + argc));
  // Output that never arrived (a full disk, `> /dev/full`) is not a success.
  if (!vigil::flush_stdout()) {
    std::cerr << "vigil " << name << ": error: cannot write standard output: " << std::strerror(errno) << "\n";
    return status == 0 ? 1 : status;
  }
  return status;
}
